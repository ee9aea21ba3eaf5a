#include "sources.hpp"

namespace minder::core {

std::unique_ptr<FrameSource> open_frame_source(const SourceSpec& spec) {
  switch (spec.kind) {
    case SourceSpec::Kind::camera:
    case SourceSpec::Kind::video: return detail::open_capture_source(spec);
    case SourceSpec::Kind::images: return detail::open_image_sequence(spec);
    case SourceSpec::Kind::synthetic: return detail::open_synthetic_source(spec);
  }
  throw std::invalid_argument("unknown source kind");
}

}  // namespace minder::core
