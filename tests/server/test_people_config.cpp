// The "people" config section → PeopleParams: values land where they belong, errors name the
// dotted key; the camera's field of view comes from the control section.
#include <gtest/gtest.h>

#include <minder/server/config_error.hpp>
#include <minder/server/control/control_config.hpp>
#include <minder/server/people/people_config.hpp>
#include <minder/server/people/people_service.hpp>

namespace minder::server {
namespace {

std::string error_key(const nlohmann::json& j) {
  try {
    (void)parse_people_config(j);
  } catch (const ConfigError& e) {
    return e.key;
  }
  return "";
}

TEST(PeopleConfig, ValuesReachTheParams) {
  const auto p = parse_people_config({{"enabled", false},
                                      {"gate_deg", 6.5},
                                      {"identity_hold_s", 30},
                                      {"max_rate_hz", 4},
                                      {"face_width_m", 0.2},
                                      {"range_ratio_max", 2.5}});
  EXPECT_FALSE(p.enabled);
  EXPECT_DOUBLE_EQ(p.identity.gate_deg, 6.5);
  EXPECT_DOUBLE_EQ(p.identity.identity_hold_s, 30.0);
  EXPECT_DOUBLE_EQ(p.max_rate_hz, 4.0);
  EXPECT_DOUBLE_EQ(p.identity.face_width_m, 0.2);
  EXPECT_DOUBLE_EQ(p.identity.range_ratio_max, 2.5);
  EXPECT_TRUE(parse_people_config(nlohmann::json::object()).enabled);
  const auto s = people_settings(parse_people_config({{"gate_deg", 7}}), parse_control_config({{"hfov_deg", 70}}));
  EXPECT_DOUBLE_EQ(s.people.identity.gate_deg, 7.0);
  EXPECT_DOUBLE_EQ(s.hfov_deg, 70.0);
}

TEST(PeopleConfig, ErrorsNameTheDottedKey) {
  EXPECT_EQ(error_key({{"enabled", "yes"}}), "people.enabled");
  EXPECT_EQ(error_key({{"gate_deg", 0}}), "people.gate_deg");
  EXPECT_EQ(error_key({{"gate_deg", 90}}), "people.gate_deg");
  EXPECT_EQ(error_key({{"identity_hold_s", -1}}), "people.identity_hold_s");
  EXPECT_EQ(error_key({{"max_rate_hz", 0}}), "people.max_rate_hz");
  EXPECT_EQ(error_key({{"face_width_m", 0.01}}), "people.face_width_m");
  EXPECT_EQ(error_key({{"range_ratio_max", 1.0}}), "people.range_ratio_max");
  EXPECT_EQ(error_key({{"gate", 5}}), "people.gate");
  EXPECT_EQ(error_key(nlohmann::json::array()), "people");
}

}  // namespace
}  // namespace minder::server
