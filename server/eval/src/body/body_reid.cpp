#include <minder/eval/body/body_reid.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>

#include <minder/core/people/body_appearance.hpp>
#include <minder/server/sim/clothing.hpp>
#include <minder/server/sim/scenarios.hpp>
#include <minder/server/sim/sim_frame_source.hpp>

namespace minder::eval {
namespace {

namespace sim = server::sim;
namespace people = core::people;

constexpr double kRad = std::numbers::pi / 180.0;
constexpr double kWorldStepS = 0.1;
constexpr double kMaxPanDeg = 100.0;  // the EVI-D30's pan range
constexpr double kSwayDeg = 12.0;     // the head's aim off the person, so bodies are seen off-centre

double angle_gap_deg(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 360.0);
  return d > 180.0 ? 360.0 - d : d;
}

double toward_robot_deg(const sim::World& w, const sim::Person& p) {
  return std::atan2(w.robot().y - p.y, w.robot().x - p.x) / kRad;
}

struct InView {
  std::size_t person = 0;
  cv::Rect shirt;            // ground truth, clipped to the image
  cv::Rect body;             // shirt and trousers, clipped to the image
  cv::Rect2f face;           // the face box a detector would give
  bool torso_visible = false;
  bool face_visible = false;
};

// Whether a nearer person's silhouette covers pixel (u, v) of person i's view.
bool hidden(const sim::World& w, const sim::HeadPose& head, const sim::CameraModel& cam, std::size_t i, double u, double v) {
  const double depth = w.distance_to(w.people()[i]);
  for (std::size_t j = 0; j < w.people().size(); ++j) {
    const sim::Person& q = w.people()[j];
    if (j == i || !w.present(q) || !(w.distance_to(q) < depth)) continue;
    const auto f = sim::project(w, head, q.x, q.y, sim::face_centre_height(q), cam);
    if (f && f->depth_m >= 0.2 && sim::silhouette(q, *f).covers(u, v)) return true;
  }
  return false;
}

// The people in view, nearest first, as render_view() draws them.
std::vector<InView> in_view(const sim::World& w, const sim::HeadPose& head, const sim::CameraModel& cam) {
  const cv::Rect image(0, 0, cam.width, cam.height);
  std::vector<InView> out;
  for (std::size_t i = 0; i < w.people().size(); ++i) {
    const sim::Person& p = w.people()[i];
    if (!w.present(p)) continue;
    const auto f = sim::project(w, head, p.x, p.y, sim::face_centre_height(p), cam);
    if (!f || f->depth_m < 0.2) continue;
    InView seen{i, {}, {}, {}, false, false};
    const cv::Rect body = sim::silhouette(p, *f).body;
    const cv::Rect shirt = sim::shirt_box(body, p, f->pixels_per_m);
    seen.shirt = shirt & image;
    seen.body = body & image;
    const cv::Point2d centre(seen.shirt.x + seen.shirt.width / 2.0, seen.shirt.y + seen.shirt.height / 2.0);
    seen.torso_visible = seen.shirt.area() * 2 >= shirt.area() && !hidden(w, head, cam, i, centre.x, centre.y);
    const auto side = static_cast<float>(sim::kFaceCropM * sim::kFaceBoxShareOfCrop * f->pixels_per_m);
    seen.face = cv::Rect2f(static_cast<float>(f->u) - side / 2, static_cast<float>(f->v) - side / 2, side, side);
    seen.face_visible = angle_gap_deg(p.facing_deg, toward_robot_deg(w, p)) <= 100.0 &&
                        (seen.face & cv::Rect2f(image)) == seen.face && !hidden(w, head, cam, i, f->u, f->v);
    out.push_back(seen);
  }
  std::sort(out.begin(), out.end(), [&](const InView& a, const InView& b) {
    return w.distance_to(w.people()[a.person]) < w.distance_to(w.people()[b.person]);
  });
  return out;
}

// The head aimed at person `a`'s chest, swaying off them with time.
sim::HeadPose aim_at(const sim::World& w, std::size_t a, double t) {
  const sim::Person& p = w.people()[a];
  const double pan = -w.bearing_to(p) + kSwayDeg * std::sin(0.7 * t + 1.3 * static_cast<double>(a));
  const double ground = std::hypot(p.x - w.robot().x, p.y - w.robot().y);
  const double tilt = std::atan2(p.height_m - 0.45 - w.params().camera_height_m, ground) / kRad;
  return {std::clamp(pan, -kMaxPanDeg, kMaxPanDeg), tilt};
}

// The world as it is, everyone facing away from the robot. A new World starts its clock at 0, so
// who is in the room is carried by the people's entry times.
sim::World turned_away(const sim::World& w) {
  std::vector<sim::Person> people = w.people();
  for (auto& p : people) {
    p.enter_s = w.present(p) ? 0.0 : std::numeric_limits<double>::infinity();
    p.facing_deg = toward_robot_deg(w, p) + 180.0;
  }
  return sim::World(w.params(), w.robot(), std::move(people));
}

std::optional<std::size_t> owner(const std::vector<InView>& seen, const cv::Rect2f& box) {
  const cv::Point2f c(box.x + box.width / 2, box.y + box.height / 2);
  for (const auto& s : seen)
    if (cv::Rect2f(s.body).contains(c)) return s.person;
  return std::nullopt;
}

}  // namespace

void BodyReidCounts::add(const BodyReidCounts& o) {
  learned_views += o.learned_views;
  trials += o.trials, correct += o.correct, wrong += o.wrong, background += o.background, missed += o.missed;
  confirmed_correct += o.confirmed_correct, confirmed_wrong += o.confirmed_wrong;
  absent_trials += o.absent_trials, absent_sightings += o.absent_sightings, absent_confirmed += o.absent_confirmed;
  rank_trials += o.rank_trials, rank1 += o.rank1;
  bearing_error_deg.insert(bearing_error_deg.end(), o.bearing_error_deg.begin(), o.bearing_error_deg.end());
}

nlohmann::json BodyReidCounts::summary() const {
  const auto rate = [](std::size_t n, std::size_t d) { return d ? static_cast<double>(n) / static_cast<double>(d) : 0.0; };
  std::vector<double> e = bearing_error_deg;
  std::sort(e.begin(), e.end());
  double mean = 0.0;
  for (const double v : e) mean += v;
  return {{"learned_views", learned_views},
          {"trials", trials},
          {"correct_rate", rate(correct, trials)},
          {"wrong_person_rate", rate(wrong, trials)},
          {"background_rate", rate(background, trials)},
          {"missed_rate", rate(missed, trials)},
          {"confirmed_correct_rate", rate(confirmed_correct, trials)},
          {"confirmed_wrong_person_rate", rate(confirmed_wrong, trials)},
          {"absent_trials", absent_trials},
          {"absent_false_rate", rate(absent_sightings, absent_trials)},
          {"absent_confirmed_false_rate", rate(absent_confirmed, absent_trials)},
          {"rank_trials", rank_trials},
          {"rank1", rate(rank1, rank_trials)},
          {"bearing_error_mean_deg", e.empty() ? 0.0 : mean / static_cast<double>(e.size())},
          {"bearing_error_p95_deg", e.empty() ? 0.0 : e[std::min(e.size() - 1, e.size() * 95 / 100)]}};
}

BodyReidCounts run_body_reid(const BodyReidOptions& o, const std::vector<cv::Mat>& faces) {
  sim::World world = sim::make_scenario(o.scenario, o.seed);
  const std::size_t n = world.people().size();
  if (faces.size() < n) throw std::invalid_argument("body: fewer face crops than the scenario's people");
  const sim::Wardrobe wardrobe = sim::dress(n, o.seed);
  const sim::CameraModel cam;
  std::vector<people::BodyModel> models(n);
  BodyReidCounts c;
  for (double t = 0.0; t < o.duration_s; t += o.step_s) {
    while (world.time() + 1e-9 < t) world.step(kWorldStepS, 0.0, 0.0);
    const bool learning = t < o.learn_s;
    const sim::World shown = learning ? world : turned_away(world);
    for (std::size_t a = 0; a < n; ++a) {
      if (!shown.present(shown.people()[a])) continue;
      const sim::HeadPose head = aim_at(shown, a, t);
      const auto binned = people::bin_colours(sim::render_view(shown, head, cam, faces, wardrobe));
      const auto seen = in_view(shown, head, cam);
      if (learning) {
        for (const auto& s : seen)
          if (s.face_visible && models[s.person].learn(people::describe(binned, people::torso_box(s.face)))) ++c.learned_views;
        continue;
      }
      std::vector<const people::BodyAppearance*> known;
      std::vector<std::size_t> known_person;
      for (std::size_t i = 0; i < n; ++i)
        if (models[i].ready()) known.push_back(&models[i].appearance()), known_person.push_back(i);
      for (std::size_t k = 0; k < known.size(); ++k) {
        const std::size_t i = known_person[k];
        const auto found = people::find_bodies(binned, *known[k], people::CameraView{cam.width, cam.hfov_deg, head.pan_deg},
                                               o.search);
        // The first sighting whose clothes are this person's rather than anyone else's known.
        const auto confirmed = std::find_if(found.begin(), found.end(), [&](const people::BodySighting& f) {
          return people::identify(people::describe(binned, f.box), known, o.identify) == k;
        });
        const auto subject = std::find_if(seen.begin(), seen.end(), [&](const InView& s) { return s.person == i && s.torso_visible; });
        if (subject == seen.end()) {
          if (std::any_of(seen.begin(), seen.end(), [](const InView& s) { return s.torso_visible; })) {
            ++c.absent_trials;
            if (!found.empty()) ++c.absent_sightings;
            if (confirmed != found.end()) ++c.absent_confirmed;
          }
          continue;
        }
        ++c.trials;
        if (confirmed != found.end()) {
          const auto who = owner(seen, confirmed->box);
          ++(who == i ? c.confirmed_correct : c.confirmed_wrong);
        }
        if (found.empty()) {
          ++c.missed;
          continue;
        }
        const auto who = owner(seen, found[0].box);
        if (!who) {
          ++c.background;
        } else if (*who != i) {
          ++c.wrong;
        } else {
          ++c.correct;
          c.bearing_error_deg.push_back(angle_gap_deg(found[0].bearing_deg, shown.bearing_to(shown.people()[i])));
        }
      }
      for (const auto& s : seen) {
        if (!s.torso_visible || !models[s.person].ready() || known.size() < 2) continue;
        const auto view = people::describe(binned, people::torso_box(s.face));
        std::size_t best = s.person;
        double best_sim = -1.0;
        for (std::size_t i = 0; i < n; ++i)
          if (models[i].ready())
            if (const double v = people::similarity(view, models[i].appearance()); v > best_sim) best = i, best_sim = v;
        ++c.rank_trials;
        if (best == s.person) ++c.rank1;
      }
    }
  }
  return c;
}

}  // namespace minder::eval
