#include <minder/hardware/link_state.hpp>

namespace minder::hw {

const char* to_string(LinkStatus s) {
  switch (s) {
    case LinkStatus::disconnected: return "disconnected";
    case LinkStatus::connecting: return "connecting";
    case LinkStatus::connected: return "connected";
    case LinkStatus::reconnecting: return "reconnecting";
    case LinkStatus::error: return "error";
  }
  return "unknown";
}

}  // namespace minder::hw
