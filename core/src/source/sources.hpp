// Internal: the concrete frame sources behind open_frame_source().
#pragma once

#include <minder/core/source/frame_source.hpp>

namespace minder::core::detail {

std::unique_ptr<FrameSource> open_capture_source(const SourceSpec& spec);   // camera:, video:
std::unique_ptr<FrameSource> open_image_sequence(const SourceSpec& spec);   // images:
std::unique_ptr<FrameSource> open_synthetic_source(const SourceSpec& spec); // synthetic

}  // namespace minder::core::detail
