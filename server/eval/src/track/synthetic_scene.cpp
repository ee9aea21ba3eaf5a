#include <minder/eval/track/synthetic_scene.hpp>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace minder::core::track {
namespace {

// Position on a segment [0, span] when moving at v from p0 and bouncing at both ends.
float bounce(float p0, float v, int k, float span) {
  if (span <= 0.f) return 0.f;
  const float period = 2.f * span;
  float p = std::fmod(p0 + v * static_cast<float>(k), period);
  if (p < 0.f) p += period;
  return p <= span ? p : period - p;
}

// The context pasted around a face may hold another annotated face of the same photo (people
// stand close in group photos). It would be a real face with no ground truth, so a correct
// track on it would count as a false one: it is cut out of the sprite (alpha 0 over its box,
// widened by a quarter each side), except where it overlaps the pasted face's own box.
// `alpha` is the sprite's mask, `face` the pasted face's box in it, the sprite = `crop` x `s`.
void hide_other_faces(const std::vector<FacePhoto>& photos, std::size_t self, const cv::Rect& crop, float s,
                      const cv::Rect2f& face, cv::Mat& alpha) {
  cv::Mat hide(alpha.size(), CV_8U, cv::Scalar(0));
  for (std::size_t j = 0; j < photos.size(); ++j) {
    if (j == self || photos[j].image.data != photos[self].image.data) continue;
    const cv::Rect2f& o = photos[j].face;
    const cv::Rect2f wide(o.x - 0.25f * o.width, o.y - 0.25f * o.height, 1.5f * o.width, 1.5f * o.height);
    const cv::Rect2f in_sprite((wide.x - static_cast<float>(crop.x)) * s, (wide.y - static_cast<float>(crop.y)) * s,
                               wide.width * s, wide.height * s);
    cv::rectangle(hide, cv::Rect(in_sprite), cv::Scalar(1), cv::FILLED);
  }
  cv::rectangle(hide, cv::Rect(face), cv::Scalar(0), cv::FILLED);
  alpha.setTo(0, hide);
}

}  // namespace

SyntheticScene::SyntheticScene(const std::vector<FacePhoto>& photos, const SceneParams& params) : params_(params) {
  if (photos.empty()) throw std::invalid_argument("synthetic scene: no face photos");
  const int n = params.type == SceneType::A ? 1 : std::max(2, params.faces);
  size_ = params.type == SceneType::A ? cv::Size(320, 240) : cv::Size(480, 360);
  std::mt19937_64 rng(params.seed);
  std::uniform_real_distribution<float> unit(0.f, 1.f);

  // Smooth background: a coarse random colour grid, upsampled, plus fine noise.
  cv::Mat coarse(6, 8, CV_8UC3);
  for (int y = 0; y < coarse.rows; ++y)
    for (int x = 0; x < coarse.cols; ++x)
      coarse.at<cv::Vec3b>(y, x) = {static_cast<uchar>(60 + 140 * unit(rng)), static_cast<uchar>(60 + 140 * unit(rng)),
                                    static_cast<uchar>(60 + 100 * unit(rng))};
  cv::Mat smooth;
  cv::resize(coarse, smooth, size_, 0, 0, cv::INTER_CUBIC);
  smooth.convertTo(background_, CV_32FC3);
  cv::Mat noise(size_, CV_32FC3);
  cv::RNG(params.seed).fill(noise, cv::RNG::NORMAL, 0.0, 6.0);
  background_ += noise;

  const float m = params.margin;
  const float sprite_w = params.face_width * (1.f + 2.f * m);
  const int lanes = params.type == SceneType::B ? n : (n + 1) / 2;
  const float lane_h = static_cast<float>(size_.height) / static_cast<float>(std::max(1, lanes));
  for (int i = 0; i < n; ++i) {
    const std::size_t photo_index = (static_cast<std::size_t>(params.seed) + static_cast<std::size_t>(i) * 7) % photos.size();
    const FacePhoto& photo = photos[photo_index];
    const cv::Rect2f f = photo.face;
    const cv::Rect2f crop_f(f.x - m * f.width, f.y - m * f.height, f.width * (1 + 2 * m), f.height * (1 + 2 * m));
    const cv::Rect crop = cv::Rect(crop_f) & cv::Rect(0, 0, photo.image.cols, photo.image.rows);
    if (crop.area() <= 0 || f.width <= 0) throw std::invalid_argument("synthetic scene: face box outside its photo");
    Actor a;
    a.photo = photo_index;
    const float s = params.face_width / f.width;
    cv::resize(photo.image(crop), a.sprite, {}, s, s, cv::INTER_AREA);
    a.face = cv::Rect2f((f.x - static_cast<float>(crop.x)) * s, (f.y - static_cast<float>(crop.y)) * s, f.width * s, f.height * s);
    a.alpha = cv::Mat(a.sprite.size(), CV_32F, cv::Scalar(0));
    cv::ellipse(a.alpha, cv::RotatedRect(cv::Point2f(a.sprite.cols / 2.f, a.sprite.rows / 2.f),
                                         cv::Size2f(a.sprite.cols * 0.95f, a.sprite.rows * 0.95f), 0),
                cv::Scalar(1), cv::FILLED);
    hide_other_faces(photos, photo_index, crop, s, a.face, a.alpha);
    cv::GaussianBlur(a.alpha, a.alpha, {0, 0}, sprite_w * 0.05);
    const float speed = params.min_speed + (params.max_speed - params.min_speed) * unit(rng);
    const float span_x = static_cast<float>(size_.width - a.sprite.cols);
    const float span_y = static_cast<float>(size_.height - a.sprite.rows);
    if (params.type == SceneType::A) {
      const float dir = 6.2831853f * unit(rng);
      a.velocity = {speed * std::cos(dir), speed * std::sin(dir)};
      a.bounds = {0, 0, span_x, span_y};
      a.start = {span_x * unit(rng), span_y * unit(rng)};
    } else if (params.type == SceneType::B) {
      // One lane each, the sprite never leaves its lane: no two faces ever overlap.
      const float top = lane_h * static_cast<float>(i);
      const float room = std::max(0.f, lane_h - static_cast<float>(a.sprite.rows));
      a.velocity = {(i % 2 ? -speed : speed), 0.3f * (unit(rng) - 0.5f)};
      a.bounds = {0, top, span_x, room};
      a.start = {span_x * unit(rng), top + room * unit(rng)};
    } else {
      // Two faces per lane, starting at opposite ends and moving toward each other: they cross
      // (and pass behind one another) twice per bounce period.
      const int lane = i / 2;
      const float top = std::min(span_y, lane_h * static_cast<float>(lane) + (lane_h - static_cast<float>(a.sprite.rows)) / 2);
      const bool left = i % 2 == 0;
      a.velocity = {left ? speed : -speed, 0.f};
      a.bounds = {0, std::max(0.f, top), span_x, 0};
      a.start = {left ? span_x * 0.1f * unit(rng) : span_x * (1.f - 0.1f * unit(rng)), std::max(0.f, top)};
    }
    actors_.push_back(std::move(a));
  }
}

cv::Point2f SyntheticScene::position(const Actor& a, int k) const {
  return {a.bounds.x + bounce(a.start.x - a.bounds.x, a.velocity.x, k, a.bounds.width),
          a.bounds.y + bounce(a.start.y - a.bounds.y, a.velocity.y, k, a.bounds.height)};
}

std::vector<std::size_t> SyntheticScene::photo_indices() const {
  std::vector<std::size_t> out;
  for (const auto& a : actors_) out.push_back(a.photo);
  return out;
}

SceneFrame SyntheticScene::render(int k) const {
  SceneFrame out;
  out.t = static_cast<double>(k) / params_.fps;
  cv::Mat canvas = background_.clone();
  std::vector<cv::Rect2f> boxes, sprites;
  for (const auto& a : actors_) {
    const cv::Point2f p = position(a, k);
    const cv::Rect at(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)), a.sprite.cols, a.sprite.rows);
    const cv::Rect clip = at & cv::Rect(0, 0, size_.width, size_.height);
    cv::Mat sprite, alpha3;
    a.sprite(clip - at.tl()).convertTo(sprite, CV_32FC3);
    cv::cvtColor(a.alpha(clip - at.tl()), alpha3, cv::COLOR_GRAY2BGR);
    const cv::Mat dst = canvas(clip);
    const cv::Mat blended = dst.mul(cv::Scalar::all(1.0) - alpha3) + sprite.mul(alpha3);
    blended.copyTo(dst);
    boxes.push_back({static_cast<float>(at.x) + a.face.x, static_cast<float>(at.y) + a.face.y, a.face.width, a.face.height});
    // The opaque core of the sprite, which hides what is behind it.
    sprites.push_back({static_cast<float>(at.x) + 0.15f * a.sprite.cols, static_cast<float>(at.y) + 0.15f * a.sprite.rows,
                       0.7f * a.sprite.cols, 0.7f * a.sprite.rows});
  }
  canvas.convertTo(out.image, CV_8UC3);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    double covered = 0.0;
    for (std::size_t j = i + 1; j < boxes.size(); ++j) covered += (boxes[i] & sprites[j]).area();
    out.faces.push_back({static_cast<int>(i), boxes[i], covered / boxes[i].area() < 0.5});
  }
  return out;
}

}  // namespace minder::core::track
