// Face photos for the synthetic scenes: reads a box list in dlib_faces' gt_boxes.csv format
// (header line, then `split,image,x,y,w,h` per face) and the images it names from `dir`. Faces
// of one image share its pixel buffer, which SyntheticScene uses to recognise the other faces
// of a photo. Throws std::invalid_argument naming the file or line when something cannot be
// read. Pure; thread-safe.
#pragma once

#include <minder/eval/track/synthetic_scene.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace minder::core::track {

struct FacePhotos {
  std::vector<FacePhoto> faces;
  std::vector<std::string> labels;  // per face, "image x,y,w,h" as in the list
};

[[nodiscard]] FacePhotos load_face_photos(const std::filesystem::path& dir, const std::filesystem::path& csv);

}  // namespace minder::core::track
