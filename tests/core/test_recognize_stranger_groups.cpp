// Online stranger grouping on generated descriptors (well-separated identities with noisy
// members), and the model-free face descriptor's basic invariances.
#include <minder/core/recognize/face_descriptor.hpp>
#include <minder/core/recognize/stranger_groups.hpp>

#include "support/face_patterns.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <set>

namespace {

namespace rec = minder::core::recognize;

rec::Descriptor unit(rec::Descriptor d) {
  double n = 0;
  for (float x : d) n += static_cast<double>(x) * x;
  for (float& x : d) x = static_cast<float>(x / std::sqrt(n));
  return d;
}

// `people` random directions in 64 dimensions, `each` noisy members per person.
struct Generated {
  std::vector<rec::Descriptor> faces;
  std::vector<int> person;
};

Generated generate(int people, int each, double noise, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> g(0.f, 1.f);
  Generated out;
  for (int p = 0; p < people; ++p) {
    rec::Descriptor centre(64);
    for (float& x : centre) x = g(rng);
    centre = unit(centre);
    for (int i = 0; i < each; ++i) {
      rec::Descriptor d = centre;
      for (float& x : d) x += static_cast<float>(noise / 8.0) * g(rng);  // |noise vector| ~ noise
      out.faces.push_back(unit(d));
      out.person.push_back(p);
    }
  }
  return out;
}

// Groups the faces in `order`, the way the server does; returns each face's group id.
std::vector<std::int64_t> group_all(const Generated& data, const std::vector<std::size_t>& order, double max_distance) {
  rec::StrangerGroups groups({max_distance});
  std::vector<std::int64_t> of(data.faces.size());
  std::int64_t next = 1;
  for (std::size_t i : order) {
    if (const auto m = groups.match(data.faces[i])) {
      groups.absorb(m->id, data.faces[i]);
      of[i] = m->id;
    } else {
      groups.add(next, data.faces[i]);
      of[i] = next++;
    }
  }
  return of;
}

std::vector<std::size_t> shuffled(std::size_t n, std::uint64_t seed) {
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  return order;
}

TEST(StrangerGroups, SeparatedPeopleGiveOnePureGroupEach) {
  // Members of one person lie about 0.3 apart, people about 1.4: any cut between works.
  const auto data = generate(8, 12, 0.3, 7);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const auto of = group_all(data, shuffled(data.faces.size(), seed), 0.8);
    std::map<int, std::set<std::int64_t>> groups_of_person;
    std::map<std::int64_t, std::set<int>> people_of_group;
    for (std::size_t i = 0; i < of.size(); ++i) {
      groups_of_person[data.person[i]].insert(of[i]);
      people_of_group[of[i]].insert(data.person[i]);
    }
    for (const auto& [p, g] : groups_of_person) EXPECT_EQ(g.size(), 1u) << "person " << p << " split, seed " << seed;
    for (const auto& [g, p] : people_of_group) EXPECT_EQ(p.size(), 1u) << "group " << g << " mixes people, seed " << seed;
  }
}

TEST(StrangerGroups, TooTightAThresholdFragmentsAndTooLooseMerges) {
  const auto data = generate(4, 10, 0.3, 11);
  const auto order = shuffled(data.faces.size(), 5);
  const auto tight = group_all(data, order, 0.05);
  EXPECT_GT(std::set<std::int64_t>(tight.begin(), tight.end()).size(), 4u);
  const auto loose = group_all(data, order, 1.99);
  EXPECT_EQ(std::set<std::int64_t>(loose.begin(), loose.end()).size(), 1u);
}

TEST(StrangerGroups, SameFacesInTheSameOrderGiveTheSameGroups) {
  const auto data = generate(6, 8, 0.6, 3);
  const auto order = shuffled(data.faces.size(), 9);
  EXPECT_EQ(group_all(data, order, 0.9), group_all(data, order, 0.9));
}

TEST(StrangerGroups, NearestGroupWinsAndTiesGoToTheLowestId) {
  const rec::Descriptor a = unit({1, 0, 0}), b = unit({0, 1, 0}), probe = unit({1, 1, 0}), near_a = unit({1, 0.2f, 0});
  rec::StrangerGroups groups({1.5}, {{5, {b, 1}}, {3, {a, 1}}});
  ASSERT_TRUE(groups.match(probe));
  EXPECT_EQ(groups.match(probe)->id, 3);  // equally far from both
  EXPECT_EQ(groups.match(near_a)->id, 3);
  EXPECT_EQ(groups.match(unit({0.1f, 1, 0}))->id, 5);
  EXPECT_FALSE(rec::StrangerGroups({0.5}, groups.groups()).match(unit({0, 0, 1})));
}

TEST(StrangerGroups, AbsorbMovesTheCentroidToTheUnitMeanOfItsMembers) {
  rec::StrangerGroups groups({1.9});
  groups.add(1, unit({1, 0}));
  const auto& g = groups.absorb(1, unit({0, 1}));
  EXPECT_EQ(g.members, 2);
  EXPECT_NEAR(g.centroid[0], std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(g.centroid[1], std::sqrt(0.5), 1e-6);
  EXPECT_THROW(groups.absorb(2, unit({1, 0})), std::out_of_range);
  groups.remove(1);
  EXPECT_FALSE(groups.match(unit({1, 0})));
  EXPECT_THROW(rec::StrangerGroups({0.0}), std::invalid_argument);
}

TEST(FaceDescriptor, IgnoresBrightnessAndContrastButTellsPatternsApart) {
  const auto describer = rec::make_lbp_describer();
  const cv::Mat face = minder::test::face_pattern(1);
  cv::Mat brighter;
  face.convertTo(brighter, CV_8U, 0.7, 40);  // monotonic: the LBP codes stay, up to rounding
  const auto d = describer->describe(face);
  double norm = 0;
  for (float x : d) norm += static_cast<double>(x) * x;
  EXPECT_NEAR(norm, 1.0, 1e-4);
  const double same = rec::descriptor_distance(d, describer->describe(brighter));
  const double other = rec::descriptor_distance(d, describer->describe(minder::test::face_pattern(2)));
  EXPECT_LT(same, other / 2);
  EXPECT_THROW((void)describer->describe(cv::Mat(56, 46, CV_8UC3)), std::invalid_argument);
  EXPECT_THROW((void)describer->describe(cv::Mat(8, 8, CV_8U, cv::Scalar(3))), std::invalid_argument);
  EXPECT_THROW((void)rec::descriptor_distance(d, rec::Descriptor(3)), std::invalid_argument);
}

}  // namespace
