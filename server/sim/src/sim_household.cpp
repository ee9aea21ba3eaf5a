#include <minder/server/sim/sim_household.hpp>

#include <algorithm>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

#include <minder/server/sim/world.hpp>

namespace minder::server::sim {
namespace {

struct Enrolled {
  std::int64_t id = 0;
  int samples = 0;
};

Enrolled enrol(Enrolment& enrolment, const std::string& name, core::Role role, const std::vector<cv::Mat>& views,
               const std::string& source) {
  std::vector<gallery::NewSample> samples;
  std::string rejected;
  for (const auto& view : views) {
    std::vector<uchar> png;
    cv::imencode(".png", view, png);
    auto checked = enrolment.check_upload(std::string(png.begin(), png.end()), "image/png");
    if (auto* s = std::get_if<gallery::NewSample>(&checked)) {
      s->source = source;
      samples.push_back(std::move(*s));
    } else {
      rejected += "; " + std::get<Rejection>(checked).message;
    }
  }
  if (samples.size() < 3)
    throw std::runtime_error("sim: only " + std::to_string(samples.size()) + " of " + std::to_string(views.size()) +
                             " enrolment views of " + name + " were accepted (rejected:" + rejected + ")");
  auto& g = enrolment.gallery();
  const auto person = g.create_person(name, role);
  g.add_samples(person.id, samples);
  if (role == core::Role::master) g.set_master(person.id);
  return {person.id, static_cast<int>(samples.size())};
}

// The faces nobody in the scenario wears, seen by the head camera as the enrolment views are:
// strangers the robot has seen, by person, as normalised crops.
std::vector<core::recognize::LabelledFace> seen_strangers(const SimFrameSource& camera, Enrolment& enrolment) {
  std::vector<core::recognize::LabelledFace> out;
  const auto& spare = camera.unworn_faces();
  for (std::size_t i = 0; i < std::min(spare.size(), kFriends); ++i)
    for (const auto& view : enrolment_views(spare[i], 1.7, camera.camera())) {
      std::vector<uchar> png;
      cv::imencode(".png", view, png);
      auto checked = enrolment.check_upload(std::string(png.begin(), png.end()), "image/png");
      if (auto* s = std::get_if<gallery::NewSample>(&checked)) out.push_back({s->crop, static_cast<int>(i)});
    }
  return out;
}

}  // namespace

std::vector<cv::Mat> enrolment_views(const cv::Mat& face, double height_m, const CameraModel& camera) {
  std::vector<cv::Mat> views;
  // Close enough for the detector's box to reach the 40 px a sample needs (it frames the face
  // tighter than the crop), a little to each side: the master steps up to the robot.
  for (const double d : {0.3, 0.4, 0.5})
    for (const double side : {-0.15, 0.0, 0.15}) views.push_back(standing_view(face, height_m, d, side, camera).image);
  return views;
}

HouseholdOutcome enrol_household(const SimFrameSource& camera, const World& world, unsigned seed,
                                 Enrolment& enrolment, std::size_t friends) {
  std::size_t who = 0;
  while (who < world.people().size() && !world.people()[who].master) ++who;
  if (who == world.people().size()) throw std::runtime_error("sim: the scenario has no master");
  struct Member {
    std::string name;
    core::Role role;
    const cv::Mat* face;
    double height_m;
  };
  std::vector<Member> household{{kMasterName, core::Role::master, &camera.face_of(who), world.people()[who].height_m}};
  const auto& spare = camera.unworn_faces();
  for (std::size_t i = 0; i < std::min(spare.size(), friends); ++i)
    household.push_back({std::string(kFriendPrefix) + std::to_string(i + 1), core::Role::known, &spare[i], 1.7});
  if (household.size() < 2 && friends > 0) throw std::runtime_error("sim: no face left for anyone but the master");

  if (friends == 0) enrolment.set_seen_strangers(seen_strangers(camera, enrolment));
  auto& g = enrolment.gallery();
  const std::string source = "sim:seed=" + std::to_string(seed);
  const auto people = g.list_people();
  const auto find = [&](const std::string& name) -> const gallery::PersonRecord* {
    for (const auto& p : people)
      if (p.name == name) return &p;
    return nullptr;
  };
  const auto from_these_faces = [&](const Member& m) {
    const auto* p = find(m.name);
    if (!p || p->samples == 0 || p->role != m.role) return false;
    for (const auto& s : g.list_samples(p->id))
      if (s.source != source) return false;
    return true;
  };
  HouseholdOutcome out;
  if (std::all_of(household.begin(), household.end(), from_these_faces)) {
    out.master_id = find(kMasterName)->id;
    for (const auto& m : household) out.samples += find(m.name)->samples;
    out.people = static_cast<int>(household.size());
    if (friends == 0) enrolment.retrain();  // with the strangers just seen
    return out;
  }
  for (const auto& m : household)
    if (const auto* p = find(m.name)) g.delete_person(p->id);
  for (const auto& m : household) {
    const auto e = enrol(enrolment, m.name, m.role, enrolment_views(*m.face, m.height_m, camera.camera()), source);
    if (m.role == core::Role::master) out.master_id = e.id;
    out.samples += e.samples;
  }
  out.people = static_cast<int>(household.size());
  out.enrolled = true;
  enrolment.retrain();
  return out;
}

}  // namespace minder::server::sim
