#include <minder/server/pipeline_factory.hpp>

namespace minder::server {
namespace {

// The config sections the stages are built from.
constexpr const char* kPipelineSections[] = {"detector", "tracker", "recognition", "attention"};

}  // namespace

core::Pipeline build_pipeline(const nlohmann::json&) {
  core::Pipeline pipeline;
  return pipeline;
}

bool pipeline_config_changed(const nlohmann::json& before, const nlohmann::json& after) {
  for (const char* key : kPipelineSections)
    if (before.value(key, nlohmann::json()) != after.value(key, nlohmann::json())) return true;
  return false;
}

}  // namespace minder::server
