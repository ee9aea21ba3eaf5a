// Image sequences with one ground-truth box per frame (OTB / MIL format), shared by the
// evaluation commands that replay them (tracking, pipeline).
//
// A sequence is a printf pattern (`DIR/img%05d.png`) over frame numbers; a GT file has one
// `x,y,w,h` line per frame (commas or tabs), `0,0,0,0` = not annotated, line 1 belonging to the
// frame given as --gt-first-frame. Bad input throws UsageError naming the file and line.
#pragma once

#include <minder/eval/command.hpp>

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

namespace minder::eval {

// One entry per line of `path`; empty = not annotated.
[[nodiscard]] std::vector<std::optional<cv::Rect2f>> read_gt(const std::string& path);

// The file name of frame `k` of `pattern`.
[[nodiscard]] std::string frame_path(const std::string& pattern, long long k);

// The GT box of frame `k` when line 1 of `gt` belongs to frame `gt_first`; empty outside the file
// or when not annotated.
[[nodiscard]] std::optional<cv::Rect2f> gt_at(const std::vector<std::optional<cv::Rect2f>>& gt,
                                              long long gt_first, long long k);

}  // namespace minder::eval
