#include "fused_detector.hpp"

#include "sweep_plan.hpp"

#include <minder/core/detect/grouping.hpp>
#include <minder/core/detect/skin_rules.hpp>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace minder::core::detail {

namespace {
// A verifier hit confirms a proposal when its centre lies inside the proposal and its width is
// within this factor of the proposal's either way: the proposer's boxes are looser than dlib's
// tight ones and clustered hits of several scales blur their size, so IoU would be too strict.
constexpr float kConfirmSizeRatio = 1.6f;
constexpr float kDuplicateIou = 0.4f;
// A proposal this covered by a face already confirmed is that face again: not verified twice.
constexpr float kAlreadyConfirmedIou = 0.5f;
// Raw proposer hits group when their sides differ by less than this share (OpenCV's own eps).
constexpr double kGroupEps = 0.2;
// The UV nonlinear region reaches down to grey (U = V = 0), so walls and shadows pass it; for
// choosing where to search, skin must also be measurably red (V above this).
constexpr double kWindowMinV = 4.0;
// The candidate cascade's scan: OpenCV's defaults for Haar (step 1.1, 3 neighbours).
constexpr double kCandidateScaleFactor = 1.1;
// ... on a second grid of levels halfway (geometrically) between those: a face whose size falls
// between two levels of the first grid gets too few neighbours on either. A finer step instead
// would change every candidate's box, and with it the tracks of faces the first grid already
// finds.
const double kBetweenLevels = 1.0 / std::sqrt(kCandidateScaleFactor);
// candidate_to_verifier_box: centre shift (candidate widths) and width ratio, verifier / candidate
// cascade, the medians over the faces both found.
constexpr float kVerifierShiftX = -0.030f;
constexpr float kVerifierShiftY = 0.006f;
constexpr float kVerifierWidth = 0.859f;
// placed_candidate: the verifier's SVM margin down to which its best window places a candidate.
// dlib's own threshold is 0; a candidate is already a cascade hit with skin, so a weaker
// verifier response only has to say where in it the face is. Much lower, weak windows beside
// the face place it, and crossing tracks switch.
constexpr double kPlacementMinMargin = -1.0;
// dlib's frontal detector window: the smallest face its scan finds, pixels.
constexpr double kHogWindow = 80.0;

bool is_window_skin(const cv::Vec3b& px) {
  const Yuv c = bgr_to_yuv(px[0], px[1], px[2]);
  return c.v > kWindowMinV && skin_uv_nonlinear(c.u, c.v);
}

cv::Point2f centre_of(const cv::Rect2f& r) { return {r.x + r.width / 2, r.y + r.height / 2}; }

bool confirms(const cv::Rect2f& hit, const cv::Rect2f& proposal) {
  return proposal.contains(centre_of(hit)) && hit.width < kConfirmSizeRatio * proposal.width &&
         proposal.width < kConfirmSizeRatio * hit.width;
}

// Two boxes of one face from different scans (the verifier's and the direct pass's): the overlap of boxes of different pyramid levels can stay below kDuplicateIou.
bool same_face(const cv::Rect2f& face, const cv::Rect2f& other) {
  return iou(face, other) > kDuplicateIou || face.contains(centre_of(other)) || other.contains(centre_of(face));
}

cv::Rect scale_rect(const cv::Rect& r, double s) {
  const int x0 = static_cast<int>(std::floor(r.x * s)), y0 = static_cast<int>(std::floor(r.y * s));
  const int x1 = static_cast<int>(std::ceil(r.br().x * s)), y1 = static_cast<int>(std::ceil(r.br().y * s));
  return {x0, y0, x1 - x0, y1 - y0};
}
}  // namespace

double centre_skin_share(const cv::Mat& bgr, const cv::Rect2f& box) {
  const cv::Rect centre = cv::Rect(cv::Rect2f(box.x + box.width * 0.25f, box.y + box.height * 0.25f,
                                              box.width * 0.5f, box.height * 0.5f)) &
                          cv::Rect(0, 0, bgr.cols, bgr.rows);
  if (centre.area() == 0) return 0.0;
  int skin = 0;
  for (int y = centre.y; y < centre.y + centre.height; ++y) {
    const auto* px = bgr.ptr<cv::Vec3b>(y);
    for (int x = centre.x; x < centre.x + centre.width; ++x)
      skin += is_skin(SkinRule::uv_nonlinear, px[x][0], px[x][1], px[x][2]) ? 1 : 0;
  }
  return static_cast<double>(skin) / centre.area();
}

cv::Rect2f candidate_to_verifier_box(const cv::Rect2f& p) {
  const float w = kVerifierWidth * p.width;
  const float cx = p.x + p.width * (0.5f + kVerifierShiftX), cy = p.y + p.height * 0.5f + p.width * kVerifierShiftY;
  return {cx - w / 2, cy - w / 2, w, w};
}

cv::Rect2f unscale_box(const cv::Rect2f& box, double scale, cv::Point2f offset) {
  const auto inv = static_cast<float>(1.0 / scale);
  return {box.x * inv + offset.x, box.y * inv + offset.y, box.width * inv, box.height * inv};
}

namespace {
// Checked before the members are built: loading the cascade and decoding dlib's detector take
// a while, and a bad parameter should fail at once.
const FusedParams& checked(const FusedParams& params) {
  if (params.scale_factor <= 1.0) throw std::invalid_argument("fused.scale_factor must be > 1");
  if (params.proposal_scale <= 0.0 || params.proposal_scale > 1.0)
    throw std::invalid_argument("fused.proposal_scale must be in (0, 1]");
  if (params.min_neighbors < 0) throw std::invalid_argument("fused.min_neighbors must be >= 0");
  if (params.min_size < 1) throw std::invalid_argument("fused.min_size must be >= 1");
  if (params.verify_size < 80) throw std::invalid_argument("fused.verify_size must be >= 80");
  if (params.verify_levels < 0) throw std::invalid_argument("fused.verify_levels must be >= 0");
  if (params.min_skin_share < 0.0 || params.min_skin_share > 1.0)
    throw std::invalid_argument("fused.min_skin_share must be in [0, 1]");
  if (params.max_search_share < 0.0 || params.max_search_share > 1.0)
    throw std::invalid_argument("fused.max_search_share must be in [0, 1]");
  if (params.skinless_min_score < params.verify_min_score)
    throw std::invalid_argument("fused.skinless_min_score must be >= fused.verify_min_score");
  if (params.direct_scan_pixels < 0) throw std::invalid_argument("fused.direct_scan_pixels must be >= 0");
  return params;
}
}  // namespace

FusedDetector::FusedDetector(const FusedParams& params, const DnnParams& network)
    : params_(checked(params)),
      proposer_(params.cascade, params.coarse_stages, params.small_coarse_stages),
      verifier_(params.verify_levels),
      direct_(0) {
  if (!params_.candidate_cascade.empty()) second_.emplace(params_.candidate_cascade);
  if (!network.model.empty()) network_.emplace(network);
}

std::optional<Detection> FusedDetector::placed_candidate(const cv::Mat& image, Detection candidate) {
  // The fixed cascade-to-dlib mapping is a median over frontal faces. On a turned face the
  // cascade's box sits toward the visible cheek, away from where dlib (and its annotations) put
  // the face, by a fifth of a face width or more. dlib's
  // window at the candidate's scale, below its confirming margin, still peaks on the face.
  // The hit's centre lies inside the candidate's box (confirms), so the shift is bounded by
  // half its size. Only the centre is taken: with one pyramid level the window's size is fixed by the scan
  // scale (about 0.86 of the box it is given), so it says nothing about the face's size, which
  // stays the mapped one.
  // No window even at that margin: the cascade hit is nothing the verifier sees as a face (a
  // skin-coloured patch of background recurs as well as a face does, so persistence alone does
  // not reject it). The caller drops such candidates where new faces are looked for.
  const auto hit = best_verifier_hit(image, candidate.box, kPlacementMinMargin);
  if (!hit) return std::nullopt;
  candidate.box += centre_of(hit->box) - centre_of(candidate.box);
  return candidate;
}

std::optional<Detection> FusedDetector::best_verifier_hit(const cv::Mat& image, const cv::Rect2f& box,
                                                          double min_margin) {
  // The crop comes from the whole image, not the scanned region: a face at a region's (or a
  // sweep slice's) edge keeps the context the verifier was trained with.
  const float pad = static_cast<float>(params_.verify_margin) * box.width;
  const cv::Rect crop = cv::Rect(cv::Rect2f(box.x - pad, box.y - pad, box.width + 2 * pad,
                                            box.height + 2 * pad)) &
                        cv::Rect(0, 0, image.cols, image.rows);
  if (crop.area() == 0) return std::nullopt;
  const double scale = params_.verify_size / static_cast<double>(box.width);
  cv::Mat patch;
  cv::resize(to_grey(image(crop)), patch, {}, scale, scale, scale < 1.0 ? cv::INTER_AREA : cv::INTER_LINEAR);
  const auto hits = verifier_.scan(patch, 0, min_margin);
  const cv::Rect2f local((box.x - crop.x) * static_cast<float>(scale),
                         (box.y - crop.y) * static_cast<float>(scale),
                         box.width * static_cast<float>(scale), box.height * static_cast<float>(scale));
  std::optional<Detection> best;
  for (const Detection& h : hits) {
    if (!confirms(h.box, local) || (best && best->score >= h.score)) continue;
    best = h;
  }
  if (!best) return std::nullopt;
  // Verified only at the confirming margin: a placement hit below it says where, not whether.
  return Detection{unscale_box(best->box, scale, cv::Point2f(crop.tl())), margin_to_score(best->score),
                   best->score >= params_.verify_min_score};
}

std::vector<Detection> FusedDetector::direct_faces(const cv::Mat& image, const cv::Rect& roi, int min_face,
                                                   int max_size) {
  // The region is shrunk to at most direct_scan_pixels, so the pass costs at most a scan of that
  // many pixels whatever the frame's size; in exchange it finds only faces of at least dlib's
  // window over that scale (smaller regions keep their resolution: every face from the window up).
  const double scale = std::min(1.0, std::sqrt(params_.direct_scan_pixels / static_cast<double>(roi.area())));
  if (max_size > 0 && kHogWindow / scale > max_size) return {};
  cv::Mat grey = to_grey(image(roi));
  if (scale < 1.0) cv::resize(grey, grey, {}, scale, scale, cv::INTER_AREA);
  std::vector<Detection> found;
  const bool colour = image.type() == CV_8UC3 && has_colour(image(roi));
  for (const Detection& h : direct_.scan(grey, 0, params_.verify_min_score)) {
    const cv::Rect2f box = unscale_box(h.box, scale, cv::Point2f(roi.tl()));
    // The same evidence rule as for proposals (step 3).
    if (colour && h.score < params_.skinless_min_score && centre_skin_share(image, box) < params_.min_skin_share)
      continue;
    // Only a slice's own upper bound applies: dlib's box of a face filling the frame is wider
    // than the frame, which the search's frame-relative limit would refuse.
    if (box.width < min_face || (max_size > 0 && box.width > max_size)) continue;
    found.push_back({box, margin_to_score(h.score), true});
  }
  return found;
}

std::vector<cv::Rect> FusedDetector::search_windows(const cv::Mat& bgr, int min_face) const {
  const cv::Rect frame(0, 0, bgr.cols, bgr.rows);
  if (params_.max_search_share <= 0.0) return {frame};
  // Classified at half resolution: a face of min_face pixels is still min_face / 2 wide there,
  // and the cost is a quarter.
  cv::Mat half;
  cv::pyrDown(bgr, half);
  cv::Mat mask(half.size(), CV_8UC1);
  for (int y = 0; y < half.rows; ++y) {
    const auto* px = half.ptr<cv::Vec3b>(y);
    auto* out = mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < half.cols; ++x) out[x] = is_window_skin(px[x]) ? 255 : 0;
  }
  cv::medianBlur(mask, mask, 3);  // isolated skin-coloured pixels are texture, not faces
  const int grow = std::max(1, min_face / 8);
  cv::dilate(mask, mask, cv::getStructuringElement(cv::MORPH_RECT, {2 * grow + 1, 2 * grow + 1}));
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  // The smallest face covers (min_face / 2)^2 half-resolution pixels, at least a quarter skin.
  const double min_area = 0.25 * (min_face / 2.0) * (min_face / 2.0);
  std::vector<cv::Rect> windows;
  for (int i = 1; i < n; ++i) {
    if (stats.at<int>(i, cv::CC_STAT_AREA) < min_area) continue;
    const cv::Rect r(2 * stats.at<int>(i, cv::CC_STAT_LEFT), 2 * stats.at<int>(i, cv::CC_STAT_TOP),
                     2 * stats.at<int>(i, cv::CC_STAT_WIDTH), 2 * stats.at<int>(i, cv::CC_STAT_HEIGHT));
    // A face is wider than its skin (hair, the cascade's own margin): pad by half a face.
    const int pad = std::max(min_face / 2, std::max(r.width, r.height) / 4);
    windows.push_back(cv::Rect(r.x - pad, r.y - pad, r.width + 2 * pad, r.height + 2 * pad) & frame);
  }
  // Overlapping windows merge, so a face is scanned once and never cut by a window edge.
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < windows.size() && !merged; ++i)
      for (std::size_t j = i + 1; j < windows.size() && !merged; ++j)
        if ((windows[i] & windows[j]).area() > 0) {
          windows[i] |= windows[j];
          windows.erase(windows.begin() + static_cast<std::ptrdiff_t>(j));
          merged = true;
        }
  }
  // Skin everywhere (a crowd, a wooden wall): the windows would cost more than one scan.
  double covered = 0.0;
  for (const cv::Rect& w : windows) covered += w.area();
  if (covered > params_.max_search_share * frame.area()) return {frame};
  return windows;
}

std::vector<Detection> FusedDetector::propose(const cv::Mat& small, const cv::Rect& window,
                                              int min_face, int max_face) {
  // min_neighbors 0: every accepted window, a lone one too, grouped by similarity (more recall
  // than OpenCV's grouping, which needs several neighbours; the verifier removes the clutter).
  return scan_window(small, params_.proposal_scale, window, min_face, max_face, [&](const cv::Mat& grey, const ScanParams& scan) {
    return params_.min_neighbors == 0 ? group_similar(proposer_.raw_hits(grey, scan), kGroupEps)
                                      : proposer_.scan(grey, scan);
  }, params_.scale_factor, params_.min_neighbors);
}

std::vector<Detection> FusedDetector::candidate_hits(const cv::Mat& small, const cv::Mat& between,
                                                     const cv::Rect& window, int min_face, int max_face) {
  const auto cascade = [&](const cv::Mat& grey, const ScanParams& scan) { return second_->scan(grey, scan); };
  const double s = params_.proposal_scale;
  std::vector<Detection> found = scan_window(small, s, window, min_face, max_face, cascade, kCandidateScaleFactor,
                                             params_.candidate_min_neighbors);
  // The second grid adds only faces the first missed: a face both find keeps the first grid's
  // box, the one the verifier mapping was measured on.
  if (!between.empty())
    for (const Detection& d : scan_window(between, s * kBetweenLevels, window, min_face, max_face, cascade,
                                        kCandidateScaleFactor, params_.candidate_min_neighbors))
      if (std::none_of(found.begin(), found.end(), [&](const Detection& f) {
            return iou(f.box, d.box) > kDuplicateIou || f.box.contains(centre_of(d.box));
          }))
        found.push_back(d);
  for (Detection& d : found) d.box = candidate_to_verifier_box(d.box);
  return found;
}

template <class Scan>
std::vector<Detection> FusedDetector::scan_window(const cv::Mat& small, double s, const cv::Rect& window, int min_face,
                                                  int max_face, Scan scan_grey, double scale_factor, int min_neighbors) {
  const cv::Rect sw = scale_rect(window, s) & cv::Rect(0, 0, small.cols, small.rows);
  const int lo = std::max(1, static_cast<int>(std::lround(min_face * s)));
  const int hi = std::min({static_cast<int>(std::lround(max_face * s)), sw.width, sw.height});
  if (sw.width < lo || sw.height < lo || hi < lo) return {};
  const ScanParams scan{HaarGrouping::opencv, scale_factor, min_neighbors, 0.0, lo, hi, params_.octave_scan};
  std::vector<Detection> found = scan_grey(small(sw), scan);
  for (Detection& d : found) d.box = unscale_box(d.box + cv::Point2f(sw.tl()), s, {0.f, 0.f});
  return found;
}

std::vector<ScanSlice> FusedDetector::plan_sweep(cv::Size size, int pieces) const {
  const auto [lo, hi] = face_size_limits(size, params_.min_size, params_.min_size_fraction, params_.max_size_fraction);
  const int window = proposer_.window().width;
  return plan_level_sweep(size, cascade_levels(window, params_.scale_factor, params_.proposal_scale, lo, hi),
                          window, lo, hi, pieces);
}

std::vector<Detection> FusedDetector::detect_roi(const cv::Mat& image, const cv::Rect& roi) {
  return detect_sized(image, roi, 0, 0);
}

std::vector<Detection> FusedDetector::detect_sized(const cv::Mat& image, const cv::Rect& roi, int min_size,
                                                   int max_size) {
  return run(image, roi, min_size, max_size, nullptr, false);
}

ScanResult FusedDetector::scan_sized(const cv::Mat& image, const cv::Rect& roi, int min_size, int max_size,
                                     bool new_faces) {
  ScanResult out;
  std::vector<Detection>* candidates = second_ ? &out.candidates : nullptr;
  out.faces = run(image, roi, min_size, max_size, candidates, new_faces);
  return out;
}

std::vector<Detection> FusedDetector::run(const cv::Mat& image, const cv::Rect& roi, int min_size, int max_size,
                                          std::vector<Detection>* candidates, bool new_faces) {
  const cv::Mat region = image(roi);
  auto [lo, hi] = face_size_limits(image.size(), params_.min_size, params_.min_size_fraction,
                                   params_.max_size_fraction);
  if (min_size > 0) lo = std::max(lo, min_size);
  if (max_size > 0) hi = std::min(hi, max_size);
  if (hi < lo) return {};
  const bool colour = region.type() == CV_8UC3 && has_colour(region);
  cv::Mat small = to_grey(region);
  if (params_.proposal_scale < 1.0)
    cv::resize(small, small, {}, params_.proposal_scale, params_.proposal_scale, cv::INTER_AREA);
  cv::Mat equalised;
  cv::equalizeHist(small, equalised);
  // Colour frames: search around skin where it is sparse. Grey frames: colour says nothing.
  const std::vector<cv::Rect> windows =
      colour ? search_windows(region, lo) : std::vector<cv::Rect>{cv::Rect(0, 0, roi.width, roi.height)};
  const cv::Point2f origin(roi.tl());
  // `equalised` at the candidate cascade's in-between levels, made when first needed; empty
  // around live tracks, where those are not scanned.
  cv::Mat between;
  std::vector<Detection> confirmed;
  for (const cv::Rect& w : windows) {
    std::vector<Detection> proposals = propose(equalised, w, lo, hi);
    std::sort(proposals.begin(), proposals.end(),
              [](const Detection& a, const Detection& b) { return a.score > b.score; });
    for (Detection& p : proposals) {
      p.box += origin;
      if (std::any_of(confirmed.begin(), confirmed.end(),
                      [&](const Detection& c) { return iou(c.box, p.box) > kAlreadyConfirmedIou; }))
        continue;
      // Skin is evidence, not a veto: faces in coloured light or of dark skin under a cast fail
      // the skin rule though dlib confirms them, so a skinless proposal needs a surer verifier.
      const bool skin = !colour || centre_skin_share(image, p.box) >= params_.min_skin_share;
      if (auto v = best_verifier_hit(image, p.box, skin ? params_.verify_min_score : params_.skinless_min_score);
          v && v->verified)
        confirmed.push_back(*v);
    }
    // Candidates need the skin cue: on grey frames a cascade hit alone is too weak a hint.
    if (!candidates || !colour) continue;
    if (new_faces && params_.candidate_between_levels && between.empty())
      cv::resize(equalised, between, {}, kBetweenLevels, kBetweenLevels, cv::INTER_LINEAR);
    for (Detection& c : candidate_hits(equalised, between, w, lo, hi)) {
      c.box += origin;
      if (centre_skin_share(image, c.box) < params_.min_skin_share) continue;
      // Around a live track the candidate only corrects it: an unplaced one keeps its mapped box.
      if (auto placed = placed_candidate(image, c)) candidates->push_back(*placed);
      else if (!new_faces) candidates->push_back(c);
    }
  }
  confirmed = suppress_overlaps(std::move(confirmed), kDuplicateIou);
  // Faces the proposer missed (at a frame's edge, turned, oddly lit) that dlib finds on its own,
  // in a detect() of the whole image without size bounds only. Not in scans or windows (the
  // tracker's paths), where every frame would pay for it and its boxes, from a coarse shrunk
  // copy, would pull the tracks.
  const bool whole_image = roi == cv::Rect(0, 0, image.cols, image.rows);
  const bool looks_for_new_faces = !candidates && whole_image && min_size == 0 && max_size == 0;
  const auto add_new = [&](std::vector<Detection> found) {
    for (Detection& d : found)
      if (std::none_of(confirmed.begin(), confirmed.end(), [&](const Detection& c) { return same_face(c.box, d.box); }))
        confirmed.push_back(d);
  };
  if (params_.direct_scan_pixels > 0 && looks_for_new_faces) add_new(direct_faces(image, roi, lo, max_size));
  if (network_ && looks_for_new_faces) {
    std::vector<Detection> found = network_->detect_roi(image, roi);
    // The bound is copied into the lambda: clang 14 (the fuzz build) cannot capture a structured binding.
    std::erase_if(found, [&, min_width = lo](const Detection& d) { return d.box.width < min_width || (max_size > 0 && d.box.width > max_size); });
    add_new(std::move(found));
  }
  if (candidates) {
    // The candidate cascade finds most confirmed faces too: those are faces, not candidates.
    *candidates = suppress_overlaps(std::move(*candidates), kDuplicateIou);
    std::erase_if(*candidates, [&](const Detection& c) {
      return std::any_of(confirmed.begin(), confirmed.end(), [&](const Detection& f) {
        return iou(f.box, c.box) > kDuplicateIou || f.box.contains(centre_of(c.box));
      });
    });
  }
  return confirmed;
}

}  // namespace minder::core::detail
