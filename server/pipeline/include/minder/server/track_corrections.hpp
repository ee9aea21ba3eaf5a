// A user's corrections of the perception's answers: "this is Y" / "not this person" for a track,
// and which track the robot is told to follow. A correction overrides the recognition vote for as
// long as its track lives and dies with it; so does the follow choice.
// Thread-safe: set from the API threads, applied on the perception strand.
#pragma once

#include <minder/core/pipeline.hpp>
#include <minder/core/recognize/model_holder.hpp>

#include <map>
#include <mutex>
#include <optional>

namespace minder::server {

class TrackCorrections {
 public:
  // nullopt = "not a known person" (the track is shown as a stranger).
  void correct(int track_id, std::optional<core::recognize::Person> who);
  void follow(std::optional<int> track_id);
  [[nodiscard]] std::optional<int> followed() const;

  // Forgets what belongs to tracks no longer in `r`, then writes the corrections into its tracks.
  void apply(core::FrameResult& r);

 private:
  mutable std::mutex mutex_;
  std::map<int, std::optional<core::recognize::Person>> corrections_;
  std::optional<int> follow_;
};

}  // namespace minder::server
