// What minderd re-applies when the effective config changes: one applier per part of the
// application, each called with the new typed config when a section it reads differs
// (ConfigChange::of), and only then.
//
//   section                                      applier
//   log_level                                    log_level
//   api                                          access, policy
//   stream                                       policy, frames
//   devices                                      devices (the device set and its control loop)
//   control                                      control (the loop alone, when devices did not
//                                                change), people
//   people                                       people
//   source                                       source
//   attention                                    scene, pipeline
//   recognition                                  strangers, pipeline
//   detector, tracker                            pipeline
//   mqtt                                         mqtt
//
// sim and data_dir are read at start only (their keys need a restart). An applier may be empty
// (that part is not there). Each applier runs on the caller's thread; posting its work elsewhere
// is its own business, so it gets the new config shared.
#pragma once

#include <minder/server/config/config.hpp>

#include <functional>
#include <memory>

namespace minder::server {

struct ConfigAppliers {
  using Apply = std::function<void(const std::shared_ptr<const Config>& after)>;
  Apply log_level, access, policy, frames, devices, control, people, source, scene, strangers, mqtt, pipeline;
};

void reapply(const ConfigChange& change, const ConfigAppliers& appliers);

}  // namespace minder::server
