#include <minder/core/recognize/calibration_folds.hpp>

#include <algorithm>
#include <map>

namespace minder::core::recognize {

FoldPlan plan_folds(const std::vector<LabelledFace>& faces, int max_folds) {
  std::map<int, std::vector<std::size_t>> by_label;
  for (std::size_t i = 0; i < faces.size(); ++i) by_label[faces[i].label].push_back(i);
  std::size_t largest = 0;
  for (const auto& [label, members] : by_label) largest = std::max(largest, members.size());
  FoldPlan plan;
  plan.folds = std::min<std::size_t>(largest, static_cast<std::size_t>(std::max(2, max_folds)));
  plan.holding_out.resize(faces.size());
  for (const auto& [label, members] : by_label)
    if (members.size() > 1)
      for (std::size_t j = 0; j < members.size(); ++j) plan.holding_out[members[j]] = j % plan.folds;
  return plan;
}

std::vector<HeldOutDistance> held_out_by_retraining(const RecognizerParams& params,
                                                    const std::vector<LabelledFace>& faces, const FoldPlan& plan) {
  std::vector<HeldOutDistance> out;
  for (std::size_t f = 0; f < plan.folds; ++f) {
    std::vector<LabelledFace> train, held;
    for (std::size_t i = 0; i < faces.size(); ++i) (plan.holding_out[i] == f ? held : train).push_back(faces[i]);
    if (held.empty()) continue;
    const auto classifier = train_classifier(params, train);
    const double unit = classifier->distance_scale();
    for (const auto& h : held) {
      HeldOutDistance r{h.label, 0.0, std::nullopt};
      // distances() is sorted: the first entry of the own class and the first of another.
      bool genuine = false;
      for (const auto& d : classifier->distances(h.face)) {
        if (d.label == h.label && !genuine) {
          r.genuine = d.distance / unit;
          genuine = true;
        } else if (d.label != h.label && !r.stranger) {
          r.stranger = ClassDistance{d.label, d.distance / unit};
        }
      }
      out.push_back(r);
    }
  }
  return out;
}

}  // namespace minder::core::recognize
