#include <minder/server/config_reapply.hpp>

#include <minder/server/pipeline_factory.hpp>

namespace minder::server {

void reapply(const ConfigChange& change, const ConfigAppliers& a) {
  const auto call = [&change](const ConfigAppliers::Apply& apply) {
    if (apply) apply(change.after);
  };
  const bool api = change.of(&Config::api).has_value();
  const bool stream = change.of(&Config::stream).has_value();
  const bool devices = change.of(&Config::devices).has_value();
  const bool control = change.of(&Config::control).has_value();
  if (change.of(&Config::log_level)) call(a.log_level);
  if (api) call(a.access);
  if (api || stream) call(a.policy);
  if (stream) call(a.frames);
  if (devices) call(a.devices);
  else if (control) call(a.control);
  if (change.of(&Config::people) || control) call(a.people);
  if (change.of(&Config::source)) call(a.source);
  if (change.of(&Config::attention)) call(a.scene);
  if (change.of(&Config::recognition)) call(a.strangers);
  if (change.of(&Config::mqtt)) call(a.mqtt);
  if (pipeline_config_changed(change)) call(a.pipeline);
}

}  // namespace minder::server
