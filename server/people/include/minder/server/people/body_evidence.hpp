// Body appearance as evidence of who a laser person is: the torso under each named face is
// learned into that identity's model (core::people::BodyModel); on a frame, each ready model is
// looked for (core::people::find_bodies) and its most similar sighting whose clothes identify()
// as that identity's rather than any other known one is a claim: "this identity's body is at this
// bearing" — unless another body beside it (boxes apart in the image) is given to the same
// identity and is nearly as similar (within IdentifyParams::margin): two people in clothes alike
// enough to be either, of whom only one can be the identity's, claim nothing (the other may be a
// stranger nobody has learned). PersonIdentities::on_bodies() pairs the claims with the laser
// people.
//
// Not thread-safe (plain state, one owner); deterministic.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include <opencv2/core.hpp>

#include <minder/core/people/body_appearance.hpp>
#include <minder/core/people/body_finder.hpp>

namespace minder::server {

struct NamedFace {
  std::int64_t person_id = 0;  // the identity recognition gave the face
  cv::Rect2f box;
};

struct BodyClaim {
  std::int64_t person_id = 0;
  double bearing_deg = 0.0;  // robot frame, counter-clockwise positive
  double similarity = 0.0;
};

struct BodyEvidenceParams {
  core::people::AppearanceParams appearance{};
  core::people::TorsoGeometry geometry{};
  core::people::LearningParams learning{};
  core::people::BodySearchParams search{};
  core::people::IdentifyParams identify{};
};

class BodyEvidence {
 public:
  explicit BodyEvidence(BodyEvidenceParams params = {}) : params_(params) {}

  // Learns the torso under each named face of a frame (binned with params().appearance).
  void learn(const core::people::BinnedImage& image, const std::vector<NamedFace>& faces);
  // The claims on a frame whose faces are `faces` (their identities are claimed by the faces
  // already, so their models are not searched for): at most one per identity.
  [[nodiscard]] std::vector<BodyClaim> claims(const core::people::BinnedImage& image, const core::people::CameraView& camera,
                                              const std::vector<NamedFace>& faces) const;
  [[nodiscard]] const BodyEvidenceParams& params() const { return params_; }
  [[nodiscard]] bool knows(std::int64_t person_id) const;  // a ready model

 private:
  // Whether a sighting beside the most similar one (theirs: most similar first) is nearly as similar.
  [[nodiscard]] bool rivalled(const std::vector<core::people::BodySighting>& theirs) const;

  BodyEvidenceParams params_;
  std::map<std::int64_t, core::people::BodyModel> models_;
};

}  // namespace minder::server
