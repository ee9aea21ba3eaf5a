// What recognition.strangers configures (schema: server/config/schema/recognition.json); see
// stranger_book.hpp for what each value does. A plain value struct.
#pragma once

#include <minder/core/recognize/stranger_groups.hpp>

#include <chrono>

namespace minder::server {

struct StrangerParams {
  bool enabled = false;
  double retention_days = 30.0;     // strangers not seen for this long are deleted
  int max_strangers = 100;          // beyond it the least recently seen stranger goes
  int thumbnails_per_stranger = 6;  // the newest are kept; they become samples on enrolment
  int crops_per_sighting = 3;
  core::recognize::StrangerGroupParams grouping;
  int vote_window = 10;  // recognition.vote.window: a track is a stranger once a full window named no one

  bool operator==(const StrangerParams&) const = default;
};

// `days` (fractional) as a clock duration: retention periods and purge ages.
[[nodiscard]] inline std::chrono::system_clock::duration days_duration(double days) {
  return std::chrono::duration_cast<std::chrono::system_clock::duration>(std::chrono::duration<double, std::ratio<86400>>(days));
}

}  // namespace minder::server
