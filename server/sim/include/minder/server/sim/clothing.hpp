// What the simulated people wear and how the room lights them: a shirt (plain or with horizontal
// stripes) and trousers per person, drawn per scenario seed from palettes of everyday clothing
// colours (no shirt in beige, pink or orange: skin tones would give the skin-colour detectors
// shirts to take for faces), and a brightness that varies across the room (a window on one
// side), so a person's clothes look darker or brighter as they walk. The body is shaded from the
// shoulders down. Pure.
#pragma once

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include <minder/server/sim/world.hpp>

namespace minder::server::sim {

struct Outfit {
  cv::Scalar shirt{150, 110, 70};   // BGR under full light
  cv::Scalar trousers{60, 50, 45};
  std::optional<cv::Scalar> stripes;  // horizontal stripes on the shirt
};

// Brightness (a factor on the clothes' colours) at a point of the room: base + slopes per metre,
// bounded to [0.45, 1.3].
struct RoomLight {
  double base = 1.0;
  double per_m_x = 0.0, per_m_y = 0.0;
  [[nodiscard]] double at(double x, double y) const;
};

struct Wardrobe {
  std::vector<Outfit> outfits;  // per person index
  RoomLight light;
};

// The outfits of `people` people and the room's light for scenario seed `seed`: shirts differ in
// colour from one another while the palette lasts; trousers and stripes are drawn freely.
[[nodiscard]] Wardrobe dress(std::size_t people, unsigned seed);

// The shirt's box inside `body` (the silhouette's body box) as draw_body() draws it.
[[nodiscard]] cv::Rect shirt_box(const cv::Rect& body, const Person& p, double pixels_per_m);

// Draws person `p`'s body into `body` (the silhouette's body box, `pixels_per_m` at their depth):
// the shirt from the shoulders to the hips, the trousers below, lit at `brightness`.
void draw_body(cv::Mat& image, const cv::Rect& body, const Person& p, double pixels_per_m, const Outfit& outfit,
               double brightness);

}  // namespace minder::server::sim
