// A background cohort of faces read from disk: images of people nobody enrolled, one person
// per image, used by Recognizer::train as background (recognizer.hpp).
//
// Two layouts: a directory of images (pgm, png, jpg; every file one person, name order), or a
// NumPy .npy array of N x H x W grey images (uint8, or float in [0, 1]; C order), such as the
// LFW subset Debian's python3-skimage ships, of which only the first `first` images are taken
// (that file holds 100 faces, then 100 non-faces). Images are returned as they are stored
// (8UC1); the caller normalises them like any crop. Pure: thread-safe.
#pragma once

#include <minder/core/recognize/classifier.hpp>
#include <minder/core/recognize/normalize.hpp>

#include <opencv2/core.hpp>

#include <cstddef>
#include <filesystem>
#include <limits>
#include <vector>

namespace minder::core::recognize {

// Throws std::runtime_error naming the file when it is missing, unreadable or malformed.
[[nodiscard]] std::vector<cv::Mat> read_face_cohort(const std::filesystem::path& path,
                                                    std::size_t first = std::numeric_limits<std::size_t>::max());

// Each cohort image as a background person: the whole image normalised as a face crop, the
// label its index.
[[nodiscard]] std::vector<LabelledFace> cohort_background(const std::vector<cv::Mat>& cohort, const NormalizeParams& np);

}  // namespace minder::core::recognize
