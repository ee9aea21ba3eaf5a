// The objects a person may look at: boxes found by the object detector in the scene image plus
// objects registered by name over REST, each either a box in the scene image or a bearing.
//
// Thread-safe: every member locks one mutex, so REST handlers and the perception strand may use
// one registry concurrently (share it by reference or shared_ptr). Ids are stable: registered
// objects get "obj-N" for life, detected ones "det-N", kept across updates while the new box
// overlaps the old one (IoU >= kMatchIou).
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace minder::core::attention {

enum class ObjectSource { detected, registered };

// What a client sends to register an object: exactly one of `box` and `bearing_deg`.
struct ObjectSpec {
  std::string name;
  std::optional<cv::Rect2f> box;      // pixels of the scene image
  std::optional<double> bearing_deg;  // robot frame: 0 = straight ahead, > 0 = toward the image's right
  double width_deg = 10.0;            // angular width, for bearing objects
  std::optional<double> range_m;      // distance from the robot; the VFOA default when empty
};

// A partial update. Setting `box` drops a bearing and setting `bearing_deg` drops a box.
struct ObjectPatch {
  std::optional<std::string> name;
  std::optional<cv::Rect2f> box;
  std::optional<double> bearing_deg;
  std::optional<double> width_deg;
  std::optional<double> range_m;
};

struct SceneObject {
  std::string id;
  std::string name;
  ObjectSource source = ObjectSource::registered;
  int number = 0;  // 1-based position left to right in list()
  std::optional<cv::Rect2f> box;
  std::optional<double> bearing_deg;
  double width_deg = 10.0;
  std::optional<double> range_m;
  // The direction from the robot, resolved for box objects through the scene camera's field of
  // view; empty for a box while no scene image size is known.
  std::optional<double> azimuth_deg;
  double azimuth_width_deg = 0.0;
};

// Why a spec or patch was refused: the offending field ("bearing_deg") and a sentence.
struct ValidationError {
  std::string field;
  std::string message;
};

using ObjectResult = std::variant<SceneObject, ValidationError>;

enum class RemoveOutcome { removed, not_found, read_only };

struct ObjectSnapshot {
  std::vector<SceneObject> objects;  // detected and registered, numbered left to right
  std::optional<cv::Size> scene_size;
};

inline constexpr double kMatchIou = 0.3;
inline constexpr std::size_t kMaxNameLength = 64;
inline constexpr double kMaxRangeM = 100.0;

// Checks one spec without registering it.
[[nodiscard]] std::optional<ValidationError> validate(const ObjectSpec& spec);

class ObjectRegistry {
 public:
  // `scene_hfov_deg`: horizontal field of view of the scene camera, which is assumed to sit at
  // the robot's camera and look the same way (it may be the main camera itself).
  explicit ObjectRegistry(double scene_hfov_deg = 60.0) : scene_hfov_deg_(scene_hfov_deg) {}

  [[nodiscard]] ObjectResult add(const ObjectSpec& spec);
  [[nodiscard]] std::optional<SceneObject> get(const std::string& id) const;
  // Empty when `id` is unknown. Detected objects may only be renamed.
  [[nodiscard]] std::optional<ObjectResult> patch(const std::string& id, const ObjectPatch& patch);
  [[nodiscard]] RemoveOutcome remove(const std::string& id);
  [[nodiscard]] std::vector<SceneObject> list() const;
  [[nodiscard]] ObjectSnapshot snapshot() const;

  // The scene camera's horizontal field of view, as configured (10..170 degrees).
  void set_scene_hfov_deg(double deg);

  // Replaces the detected objects with `boxes` found in a scene image of size `scene`.
  void set_detected(const std::vector<cv::Rect>& boxes, cv::Size scene);
  // The scene image size, for resolving registered boxes when nothing is detected.
  void set_scene_size(cv::Size scene);

 private:
  [[nodiscard]] std::vector<SceneObject> ordered() const;  // caller holds mu_
  void resolve(SceneObject& o) const;                      // caller holds mu_

  mutable std::mutex mu_;
  double scene_hfov_deg_;
  std::vector<SceneObject> registered_;
  std::vector<SceneObject> detected_;
  std::optional<cv::Size> scene_size_;
  std::uint64_t next_registered_ = 1;
  std::uint64_t next_detected_ = 1;
};

[[nodiscard]] const char* to_string(ObjectSource s);

}  // namespace minder::core::attention
