#include <gtest/gtest.h>

#include "measured_quantity.hpp"
#include "quantity_text.hpp"
#include "temp_files.hpp"

using namespace pasim;
using namespace pasim::plugins::control;

namespace {
constexpr double kn = units::knot, deg = units::deg;

// The air's velocity (NED) of a true wind of `tws` coming from `twd` (clockwise from north).
Vec3 wind_from(double twd, double tws) { return -tws * Vec3(std::cos(twd), std::sin(twd), 0.0); }
}  // namespace

TEST(MeasuredQuantity, WindTriangleOfThesisTableB1) {
  // Thesis table B.1: TWS 8 kn, TWA 70 deg, BSP 8.407 kn -> AWS 13.442 kn, AWA 34.004 deg
  // (shared/reference/README.md): the boat heads north, the wind comes from 070.
  RigidBodyState s;
  s.velocity_body = Vec3(8.407 * kn, 0, 0);
  EnvironmentSample env;
  env.wind_ned = wind_from(70 * deg, 8 * kn);
  EXPECT_NEAR(measure(Measured::twa, s, env) / deg, 70.0, 1e-9);  // starboard tack: positive
  EXPECT_NEAR(measure(Measured::tws, s, env) / kn, 8.0, 1e-12);
  // The table's inputs are rounded to 3 decimals: 1e-3 kn of BSP is 1e-3 deg of AWA.
  EXPECT_NEAR(measure(Measured::aws, s, env) / kn, 13.442, 1e-3);
  EXPECT_NEAR(measure(Measured::awa, s, env) / deg, 34.004, 1.5e-3);
  EXPECT_NEAR(measure(Measured::vmg, s, env) / kn, 8.407 * std::cos(70 * deg), 1e-9);  // upwind: positive
  EXPECT_NEAR(measure(Measured::boat_speed, s, env) / kn, 8.407, 1e-12);
  // Port tack: the mirror image, negative angles.
  env.wind_ned = wind_from(-70 * deg, 8 * kn);
  EXPECT_NEAR(measure(Measured::twa, s, env) / deg, -70.0, 1e-9);
  EXPECT_NEAR(measure(Measured::awa, s, env) / deg, -34.004, 1.5e-3);
  // Running dead downwind: VMG negative, TWA 180 deg.
  env.wind_ned = wind_from(180 * deg, 8 * kn);
  EXPECT_NEAR(measure(Measured::vmg, s, env) / kn, -8.407, 1e-9);
  EXPECT_NEAR(std::abs(measure(Measured::twa, s, env)) / deg, 180.0, 1e-9);
  // Heading east with the wind from the north: TWA -90 deg (wind over the port side).
  s.attitude = Vec3(0, 0, 90 * deg);
  env.wind_ned = wind_from(0.0, 8 * kn);
  EXPECT_NEAR(measure(Measured::twa, s, env) / deg, -90.0, 1e-9);
}

TEST(MeasuredQuantity, AttitudeHeightSpeedsAndRates) {
  RigidBodyState s;
  s.attitude = Vec3(-5 * deg, 3 * deg, -10 * deg);
  s.position_ned = Vec3(1, 2, -0.4);
  s.velocity_body = Vec3(5, 0.2, 0);
  s.rates_body = Vec3(0.1, -0.2, 0.3);
  const EnvironmentSample env;
  EXPECT_NEAR(measure(Measured::heel, s, env) / deg, -5.0, 1e-12);  // port side down
  EXPECT_NEAR(measure(Measured::pitch, s, env) / deg, 3.0, 1e-12);
  EXPECT_NEAR(measure(Measured::heading, s, env) / deg, 350.0, 1e-9);  // compass heading in [0, 360)
  EXPECT_DOUBLE_EQ(measure(Measured::height, s, env), 0.4);
  EXPECT_DOUBLE_EQ(measure(Measured::sinkage, s, env), -0.4);
  EXPECT_DOUBLE_EQ(measure(Measured::surge_speed, s, env), 5.0);
  // Over ground, horizontal: the pitched surge velocity loses its vertical part.
  const Vec3 v = frames::body_to_earth(s.attitude) * s.velocity_body;
  EXPECT_NEAR(measure(Measured::boat_speed, s, env), std::hypot(v.x(), v.y()), 1e-12);
  EXPECT_LT(measure(Measured::boat_speed, s, env), std::hypot(5.0, 0.2));
  // Sliding to starboard: positive leeway. It is through the water: a current that
  // carries the boat sideways is not leeway.
  s.attitude = Vec3::Zero();
  EXPECT_NEAR(measure(Measured::leeway, s, env), std::atan2(0.2, 5.0), 1e-12);
  EnvironmentSample with_current;
  with_current.current_ned = Vec3(0, 0.2, 0);  // the water moves east with the boat
  EXPECT_NEAR(measure(Measured::leeway, s, with_current), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(measure(Measured::roll_rate, s, env), 0.1);
  EXPECT_DOUBLE_EQ(measure(Measured::pitch_rate, s, env), -0.2);
  EXPECT_DOUBLE_EQ(measure(Measured::yaw_rate, s, env), 0.3);
}

TEST(MeasuredQuantity, AnglesWrapAndNamesAreChecked) {
  EXPECT_NEAR(wrap_angle(190 * deg) / deg, -170.0, 1e-9);
  EXPECT_NEAR(wrap_angle(-190 * deg) / deg, 170.0, 1e-9);
  EXPECT_NEAR(wrap_angle(units::pi), units::pi, 0.0);
  EXPECT_NEAR(wrap_angle(-units::pi), units::pi, 0.0);  // (-pi, pi]
  EXPECT_NEAR(wrap_angle(720 * deg + 1e-3), 1e-3, 1e-12);
  for (const auto& q : measured_quantities) EXPECT_EQ(info(parse_measured(q.name, {})).name, q.name);
  const ConfigError e = test::config_error([] { parse_measured("heeling", SourceLocation::in_file("a.yaml")); });
  EXPECT_NE(std::string(e.what()).find("one of: heel, pitch, heading"), std::string::npos) << e.what();
}

TEST(QuantityText, ReadsNumbersWithUnitsAndChecksDimensions) {
  const auto q = read_quantity_text("0.02 m/deg", {});
  EXPECT_NEAR(q.value, 0.02 / deg, 1e-12);
  ASSERT_TRUE(q.dimension);
  EXPECT_EQ(*q.dimension, units::Dimension::length() / units::Dimension::angle());
  const auto ki = read_quantity_text("0.5 m/deg/s", {});
  EXPECT_EQ(*ki.dimension, units::Dimension::length() / units::Dimension::angle() / units::Dimension::time());
  const auto bare = read_quantity_text("+3", {});
  EXPECT_FALSE(bare.dimension);
  EXPECT_DOUBLE_EQ(bare.value, 3.0);
  check_dimension(bare, units::Dimension::length(), "anything");  // bare numbers are SI of what is expected
  SourceLocation at = SourceLocation::in_file("s.yaml");
  at.line = 7;
  const auto wrong = read_quantity_text("2 deg", at);
  const ConfigError e = test::config_error([&] { check_dimension(wrong, units::Dimension::length(), "the limit"); });
  EXPECT_EQ(e.where().line, 7);
  EXPECT_NE(std::string(e.what()).find("'2 deg' is in rad but the limit must be in m"), std::string::npos) << e.what();
  EXPECT_NE(std::string(test::config_error([&] { read_quantity_text("fast", at); }).what()).find("expected a number"),
            std::string::npos);
  EXPECT_NE(std::string(test::config_error([&] { read_quantity_text("3 furlong", at); }).what()).find("furlong"),
            std::string::npos);
}
