# minder::server_base — what every server library shares: ConfigError (a bad key, named),
# the config schema (server/config/schema/*.json, embedded), SectionReader (every config section's
# reader, which takes each key's type, bounds and default from the schema) and the log.
minder_server_library(server_base nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(minder_server_base PUBLIC MINDER_VERSION="${PROJECT_VERSION}")
# The config schema fragments (one per top-level key) are embedded into the binary. Each file is a
# configure dependency, so editing a fragment regenerates the embedded copy.
file(GLOB minder_schema_fragments CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/server/config/schema/*.json)
set(minder_schema_entries "")
foreach(fragment IN LISTS minder_schema_fragments)
  get_filename_component(key ${fragment} NAME_WE)
  file(READ ${fragment} text)
  string(APPEND minder_schema_entries "      {\"${key}\", R\"minder_schema(${text})minder_schema\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${fragment})
endforeach()
set(minder_schema_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/config_schema_fragments.cpp)
file(CONFIGURE OUTPUT ${minder_schema_cpp} CONTENT "// Generated from server/config/schema/*.json by server/base/CMakeLists.txt. Do not edit.
#include <string_view>
#include <utility>
#include <vector>

namespace minder::server::detail {

const std::vector<std::pair<std::string_view, std::string_view>>& config_schema_fragments() {
  static const std::vector<std::pair<std::string_view, std::string_view>> fragments = {
${minder_schema_entries}  };
  return fragments;
}

}  // namespace minder::server::detail
" @ONLY)

target_sources(minder_server_base PRIVATE ${minder_schema_cpp})
