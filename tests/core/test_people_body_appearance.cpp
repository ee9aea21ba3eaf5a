// Torso appearance and the body finder on drawn scenes: people in different clothing before a
// wall, their torsos learned under their faces, then looked for with the faces gone, under other
// lighting, partly hidden, or absent.
#include <minder/core/people/body_appearance.hpp>
#include <minder/core/people/body_finder.hpp>
#include <minder/core/people/camera_bearing.hpp>

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <optional>
#include <vector>

namespace {

namespace people = minder::core::people;

struct Clothes {
  cv::Scalar shirt, trousers;
  std::optional<cv::Scalar> stripes;  // horizontal stripes of this colour on the shirt
};

struct Drawn {
  int centre_x;
  int face_px;
  Clothes clothes;
  bool face_visible = true;
};

const Clothes kRedShirt{{40, 40, 200}, {90, 60, 40}, {}};
const Clothes kGreenStriped{{60, 160, 60}, {40, 40, 40}, cv::Scalar(230, 230, 230)};
const Clothes kBlueShirt{{170, 90, 30}, {60, 60, 60}, {}};

cv::Rect face_of(const Drawn& d, int top = 40) { return {d.centre_x - d.face_px / 2, top, d.face_px, d.face_px}; }

// A wall and floor, and each person: a face (or the back of the head), shoulders-wide shirt and
// trousers below. Brightness scales everything (the lighting).
cv::Mat scene(const std::vector<Drawn>& people, double brightness = 1.0) {
  cv::Mat img(240, 320, CV_8UC3, cv::Scalar(170, 180, 185));
  img.rowRange(150, 240).setTo(cv::Scalar(95, 110, 125));
  for (const auto& p : people) {
    const cv::Rect face = face_of(p);
    const int shoulder = p.face_px * 5 / 2;
    const cv::Rect shirt(p.centre_x - shoulder / 2, face.y + face.height, shoulder, p.face_px * 7 / 2);
    const cv::Rect legs(p.centre_x - shoulder * 2 / 5, shirt.y + shirt.height, shoulder * 4 / 5, p.face_px * 5);
    cv::rectangle(img, legs, p.clothes.trousers, cv::FILLED);
    cv::rectangle(img, shirt, p.clothes.shirt, cv::FILLED);
    if (p.clothes.stripes)
      for (int y = shirt.y + p.face_px / 4; y < shirt.y + shirt.height; y += p.face_px / 2)
        cv::rectangle(img, cv::Rect(shirt.x, y, shirt.width, std::max(1, p.face_px / 5)), *p.clothes.stripes, cv::FILLED);
    cv::ellipse(img, (face.tl() + face.br()) / 2, face.size() / 2, 0, 0, 360,
                p.face_visible ? cv::Scalar(120, 150, 210) : cv::Scalar(30, 40, 55), cv::FILLED);
  }
  cv::Mat lit;
  img.convertTo(lit, -1, brightness);
  return lit;
}

// The model learned from a few frames of `who` with the face tracked, moving a little.
people::BodyModel learned(const Drawn& who, const std::vector<Drawn>& others) {
  people::BodyModel model;
  for (int i = 0; i < 5; ++i) {
    Drawn p = who;
    p.centre_x += 2 * i;
    std::vector<Drawn> all = others;
    all.push_back(p);
    const auto binned = people::bin_colours(scene(all));
    EXPECT_TRUE(model.learn(people::describe(binned, people::torso_box(cv::Rect2f(face_of(p))))));
  }
  EXPECT_TRUE(model.ready());
  return model;
}

std::vector<people::BodySighting> search(const cv::Mat& img, const people::BodyModel& model) {
  return people::find_bodies(people::bin_colours(img), model.appearance(), people::CameraView{});
}

bool on(const people::BodySighting& s, const Drawn& p) {
  const float cx = s.box.x + s.box.width / 2;
  return std::abs(cx - static_cast<float>(p.centre_x)) < static_cast<float>(p.face_px);
}

TEST(TorsoBox, LiesBelowTheFaceScaledByItAndInvertsToTheFace) {
  const cv::Rect2f face(100, 50, 20, 20);
  const cv::Rect2f torso = people::torso_box(face);
  EXPECT_GT(torso.y, face.y + face.height);
  EXPECT_NEAR(torso.x + torso.width / 2, 110.0f, 1e-4);
  const cv::Rect2f bigger = people::torso_box(cv::Rect2f(100, 50, 40, 40));
  EXPECT_NEAR(bigger.width, 2 * torso.width, 1e-4);
  const cv::Rect2f back = people::face_above(torso);
  EXPECT_NEAR(back.x, face.x, 1e-3);
  EXPECT_NEAR(back.y, face.y, 1e-3);
  EXPECT_NEAR(back.width, face.width, 1e-3);
}

TEST(BodyAppearance, SameClothesUnderDimmerLightAreAlikeAndOtherClothesAreNot) {
  const Drawn red{100, 24, kRedShirt}, blue{100, 24, kBlueShirt}, green{100, 24, kGreenStriped};
  const auto torso = people::torso_box(cv::Rect2f(face_of(red)));
  const auto bright = people::describe(people::bin_colours(scene({red})), torso);
  const auto dim = people::describe(people::bin_colours(scene({red}, 0.55)), torso);
  EXPECT_GT(people::similarity(bright, dim), 0.85);
  EXPECT_LT(people::similarity(bright, people::describe(people::bin_colours(scene({blue})), torso)), 0.5);
  EXPECT_LT(people::similarity(bright, people::describe(people::bin_colours(scene({green})), torso)), 0.5);
  EXPECT_NEAR(people::similarity(bright, bright), 1.0, 1e-6);
}

TEST(BodyAppearance, TorsoMostlyOutsideTheImageIsNotSeen) {
  const auto binned = people::bin_colours(scene({}));
  EXPECT_FALSE(people::describe(binned, cv::Rect2f(300, 200, 60, 80)).seen());
  EXPECT_EQ(people::similarity(people::describe(binned, cv::Rect2f(300, 200, 60, 80)),
                               people::describe(binned, cv::Rect2f(10, 10, 60, 80))),
            0.0);
}

TEST(BodyAppearance, IdentifiesTheWearerOnlyWhenAheadOfTheOthers) {
  const auto torso = people::torso_box(cv::Rect2f(face_of({100, 24, kRedShirt})));
  const auto of = [&](const Clothes& c, double light = 1.0) {
    return people::describe(people::bin_colours(scene({{100, 24, c}}, light)), torso);
  };
  const auto red = of(kRedShirt), blue = of(kBlueShirt), green = of(kGreenStriped);
  EXPECT_EQ(people::identify(of(kRedShirt, 0.7), {&blue, &red, &green}), 1u);
  EXPECT_EQ(people::identify(of(kGreenStriped), {&blue, &red, &green}), 2u);
  // Two people dressed alike: neither is named.
  EXPECT_FALSE(people::identify(of(kRedShirt), {&red, &red}).has_value());
  // Nobody known wears it.
  EXPECT_FALSE(people::identify(of(kRedShirt), {&blue, &green}).has_value());
  EXPECT_FALSE(people::identify(red, {}).has_value());
}

TEST(BodyModel, IgnoresAnOccluderOnceReadyAndRelearnsWhenTheChangeLasts) {
  people::LearningParams params;
  params.relearn_after = 4;
  people::BodyModel model(params);
  const auto torso = people::torso_box(cv::Rect2f(face_of({100, 24, kRedShirt})));
  const auto red = people::describe(people::bin_colours(scene({{100, 24, kRedShirt}})), torso);
  const auto blue = people::describe(people::bin_colours(scene({{100, 24, kBlueShirt}})), torso);
  for (int i = 0; i < params.min_samples; ++i) EXPECT_TRUE(model.learn(red));
  for (int i = 0; i < params.relearn_after - 1; ++i) EXPECT_FALSE(model.learn(blue));
  EXPECT_GT(people::similarity(model.appearance(), red), 0.95);
  EXPECT_TRUE(model.learn(blue));  // the change lasted: a new model
  EXPECT_GT(people::similarity(model.appearance(), blue), 0.95);
  EXPECT_FALSE(model.ready());
  EXPECT_FALSE(model.learn(people::BodyAppearance{}));
}

TEST(BodyFinder, FindsTheLearnedPersonWithTheFaceTurnedAwayAndNotTheOther) {
  const Drawn a{90, 22, kRedShirt}, b{220, 22, kGreenStriped};
  const auto model_a = learned(a, {b});
  Drawn a_back = a, b_back = b;
  a_back.face_visible = b_back.face_visible = false;
  // They have swapped places: position alone would pick the wrong one.
  a_back.centre_x = b.centre_x, b_back.centre_x = a.centre_x;
  const auto found = search(scene({a_back, b_back}), model_a);
  ASSERT_FALSE(found.empty());
  EXPECT_TRUE(on(found[0], a_back));
  for (const auto& s : found) EXPECT_FALSE(on(s, b_back)) << "the other person matched at " << s.similarity;
}

TEST(BodyFinder, FindsThePersonUnderOtherLightingAndAtAnotherDistance) {
  const Drawn a{120, 22, kBlueShirt}, b{250, 22, kRedShirt};
  const auto model_a = learned(a, {b});
  Drawn far = a;
  far.face_px = 16, far.centre_x = 200, far.face_visible = false;
  const auto found = search(scene({far, b}, 0.6), model_a);
  ASSERT_FALSE(found.empty());
  EXPECT_TRUE(on(found[0], far));
}

TEST(BodyFinder, FindsThePersonPartlyHidden) {
  const Drawn a{150, 24, kGreenStriped}, b{40, 24, kBlueShirt};
  const auto model_a = learned(a, {b});
  Drawn hidden = a;
  hidden.face_visible = false;
  cv::Mat img = scene({hidden, b});
  // A door frame covers a third of the torso's width.
  cv::rectangle(img, cv::Rect(hidden.centre_x - 30, 0, 20, 240), cv::Scalar(40, 70, 100), cv::FILLED);
  const auto found = search(img, model_a);
  ASSERT_FALSE(found.empty());
  EXPECT_TRUE(on(found[0], hidden));
}

TEST(BodyFinder, FindsNothingWhenThePersonIsAbsent) {
  const Drawn a{100, 22, kRedShirt}, b{220, 22, kGreenStriped}, c{60, 20, kBlueShirt};
  const auto model_a = learned(a, {b});
  Drawn b_back = b, c_back = c;
  b_back.face_visible = c_back.face_visible = false;
  EXPECT_TRUE(search(scene({b_back, c_back}), model_a).empty());
  EXPECT_TRUE(search(scene({}), model_a).empty());
  EXPECT_TRUE(people::find_bodies(people::bin_colours(scene({})), people::BodyAppearance{}, {}).empty());
}

TEST(BodyFinder, BearingComesFromTheCameraModelAndThePan) {
  const Drawn a{160, 22, kRedShirt};
  const auto model_a = learned(a, {});
  Drawn back = a;
  back.face_visible = false;
  const auto binned = people::bin_colours(scene({back}));
  const auto ahead = people::find_bodies(binned, model_a.appearance(), people::CameraView{320, 48.8, 0.0});
  const auto panned = people::find_bodies(binned, model_a.appearance(), people::CameraView{320, 48.8, 20.0});
  ASSERT_FALSE(ahead.empty());
  ASSERT_FALSE(panned.empty());
  EXPECT_NEAR(ahead[0].bearing_deg, 0.0, 3.0);
  EXPECT_NEAR(panned[0].bearing_deg, ahead[0].bearing_deg - 20.0, 1e-6);  // panned right: clockwise
  EXPECT_LT(people::camera_bearing_deg(300, 320, 48.8, 0.0), -20.0);       // image right: clockwise
}

}  // namespace
