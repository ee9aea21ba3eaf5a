#include <minder/core/track/cues.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

namespace minder::core::track {

double bhattacharyya(std::span<const float> p, std::span<const float> q) {
  if (p.size() != q.size()) throw std::invalid_argument("bhattacharyya: histogram lengths differ");
  const double sp = std::accumulate(p.begin(), p.end(), 0.0);
  const double sq = std::accumulate(q.begin(), q.end(), 0.0);
  if (sp <= 0.0 || sq <= 0.0) return 0.0;
  double bc = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) bc += std::sqrt(double(p[k]) * double(q[k]));
  return std::clamp(bc / std::sqrt(sp * sq), 0.0, 1.0);
}

double motion_likelihood(const MotionTerms& m) {
  const double ratio = m.adis > 0.0 ? m.dis / m.adis : 0.0;
  if (m.dis <= m.adis) return ratio * 0.25 + m.vote * 0.2 + 0.6;
  return ratio * 0.35 + m.vote * 0.2 + 0.2;
}

double orientation_deg(cv::Point2d from_mean, cv::Point2d to) {
  const double dx = to.x - from_mean.x;
  const double dy = to.y - from_mean.y;
  if (dx == 0.0) return dy >= 0.0 ? 90.0 : -90.0;
  return std::atan(dy / dx) * 180.0 / std::numbers::pi;
}

namespace {
int bin_of(double deg) { return std::clamp(static_cast<int>(std::floor((deg + 90.0) / 45.0)), 0, 3); }
}  // namespace

int orientation_bin(cv::Point2d from_mean, cv::Point2d to) { return bin_of(orientation_deg(from_mean, to)); }

void CentreHistory::push(cv::Point2d centre) {
  if (!centres_.empty()) {
    angles_.push_back(orientation_deg(mean(), centre));
    if (angles_.size() > capacity_) angles_.pop_front();
  }
  centres_.push_back(centre);
  if (centres_.size() > capacity_) centres_.pop_front();
}

void CentreHistory::clear() {
  centres_.clear();
  angles_.clear();
}

std::vector<int> CentreHistory::orientations() const {
  std::vector<int> bins;
  bins.reserve(angles_.size());
  for (const double a : angles_) bins.push_back(bin_of(a));
  return bins;
}

cv::Point2d CentreHistory::mean() const {
  cv::Point2d sum(0, 0);
  for (const auto& c : centres_) sum += c;
  return centres_.empty() ? sum : sum * (1.0 / double(centres_.size()));
}

MotionTerms motion_terms(const CentreHistory& history, cv::Point2d candidate, OrientationVote vote) {
  MotionTerms m;
  if (history.size() == 0) return m;
  const cv::Point2d a = history.mean();
  m.dis = std::hypot(candidate.x - a.x, candidate.y - a.y);
  for (const auto& c : history.centres()) m.adis += std::hypot(candidate.x - c.x, candidate.y - c.y);
  m.adis /= double(history.size());
  const auto& past = history.angles();
  if (!past.empty()) {
    const double deg = orientation_deg(a, candidate);
    const int bin = bin_of(deg);
    const auto same = std::count_if(past.begin(), past.end(), [&](double p) {
      if (vote == OrientationVote::bins) return bin_of(p) == bin;
      const double d = std::abs(p - deg);  // orientations are modulo 180: -89 and 89 agree
      return std::min(d, 180.0 - d) < 22.5;
    });
    m.vote = double(same) / double(past.size());
  }
  return m;
}

double motion_cue(const CentreHistory& history, cv::Point2d candidate, OrientationVote vote) {
  if (history.size() == 0) return 1.0;
  return std::clamp(motion_likelihood(motion_terms(history, candidate, vote)), 0.0, 1.0);
}

double combine_cues(double colour, double edge, double motion, double alpha) {
  const double a = std::clamp(alpha, 0.0, 1.0);
  const double b = 1.0 - a;
  return (1.0 - a) * b * colour + a * b * edge + (1.0 - b) * motion;
}

}  // namespace minder::core::track
