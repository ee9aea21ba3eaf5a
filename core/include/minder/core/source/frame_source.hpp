// Frame sources: where camera images come from. One interface for a V4L2 camera, a video file,
// an image sequence and a generated synthetic scene.
//
// Spec syntax (the `--source` flag and config `source.spec`):
//   camera:INDEX | camera:/dev/videoN        V4L2 through cv::VideoCapture
//   video:FILE                               any file OpenCV's FFmpeg backend reads
//   images:DIR | images:DIR/name%05d.png     sorted image sequence (png, jpg, jpeg, bmp, pgm, ppm, tif)
//   synthetic                                generated moving shapes, no files
// followed by optional `?key=value&key=value` options: `fps=F` (pacing and timestamps; files and
// synthetic default to 30, 0 = as fast as possible), `loop=true|false`, and for synthetic
// `width=W&height=H&seed=S`.
//
// Thread-safety: a FrameSource is used by one thread at a time (the capture thread).
#pragma once

#include <minder/core/types.hpp>

#include <memory>
#include <optional>
#include <string>

namespace minder::core {

struct SourceSpec {
  enum class Kind { camera, video, images, synthetic };
  Kind kind = Kind::synthetic;
  std::string target;             // device index or path, file path, directory or pattern
  std::optional<double> fps;      // frames per second; nullopt = the source's own default
  bool loop = false;              // restart at the end instead of stopping
  int width = 640;                // synthetic only
  int height = 480;               // synthetic only
  unsigned seed = 1;              // synthetic only
};

// Parses a spec string. Throws std::invalid_argument naming the bad part.
[[nodiscard]] SourceSpec parse_source_spec(const std::string& spec);

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // The next frame, or nullopt when the source has ended (and does not loop) or failed.
  // Does not sleep: pacing to `fps()` is the caller's job, so replays can run unpaced.
  [[nodiscard]] virtual std::optional<Frame> next() = 0;
  // Nominal rate; 0 = unpaced (as fast as frames can be produced). A live camera reports its
  // driver's rate and is paced by the device itself (`live()`).
  [[nodiscard]] virtual double fps() const = 0;
  [[nodiscard]] virtual bool live() const = 0;
  [[nodiscard]] virtual std::string description() const = 0;
};

// Opens the source. Throws std::runtime_error when it cannot be opened (no such device, empty
// directory, unreadable file), with the spec in the message.
[[nodiscard]] std::unique_ptr<FrameSource> open_frame_source(const SourceSpec& spec);

}  // namespace minder::core
