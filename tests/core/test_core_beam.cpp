// The beam link model's formulas (SPEC §14) against values computed another way: J1 by its
// integral, the spec's hand figures for G, α_air and R0, and the float build against double.
#include <gtest/gtest.h>

#include <cmath>

#include "sappo/core/beam.hpp"
#include "sappo/core/deployment.hpp"
#include "sappo/core/sites.hpp"

namespace sappo::core::beam {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// J1(x) = (1/π) ∫₀^π cos(τ − x sin τ) dτ by Simpson's rule: independent of the series.
double j1_by_integral(double x) {
  const int n = 2000;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double t = kPi * i / n;
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += w * std::cos(t - x * std::sin(t));
  }
  return sum * (kPi / n) / 3.0 / kPi;
}

// k·a for 40 kHz at 20 °C (c = 343.2146 m/s) and a = 6.3 mm.
const double kKa = 2 * kPi * 40000.0 / 343.2146 * 0.0063;

TEST(BeamModel, PistonDirectivityIsTwoJ1OverXAcrossTheMainLobe) {
  EXPECT_DOUBLE_EQ(piston_directivity(0.0), 1.0);
  for (double x = 0.05; x < kFirstNull; x += 0.05) {
    EXPECT_NEAR(piston_directivity(x), 2.0 * j1_by_integral(x) / x, 1e-9) << "x = " << x;
  }
  EXPECT_NEAR(piston_directivity(kFirstNull), 0.0, 1e-9);
}

TEST(BeamModel, GainAt0_15_30_45DegreesOffAxis) {
  EXPECT_DOUBLE_EQ(gain_db(0.0, kKa, -20.0), 0.0);
  for (const double deg : {15.0, 30.0, 45.0}) {
    const double x = kKa * std::sin(deg * kDeg);
    const double by_hand = 20.0 * std::log10(std::fabs(2.0 * j1_by_integral(x) / x));
    EXPECT_NEAR(gain_db(std::sin(deg * kDeg), kKa, -20.0), std::max(-20.0, by_hand), 1e-6) << deg << "°";
  }
  // SPEC §14's figure for the cone's edge.
  EXPECT_NEAR(gain_db(std::sin(15.0 * kDeg), kKa, -20.0), -1.59, 0.01);
  // Past the first null the floor holds; the gain never rises again off axis.
  EXPECT_DOUBLE_EQ(gain_db(std::sin(80.0 * kDeg), kKa, -20.0), -20.0);
  EXPECT_DOUBLE_EQ(gain_db(std::sin(80.0 * kDeg), kKa, -35.0), -35.0);
  double last = 0.0;
  for (double deg = 0.0; deg <= 90.0; deg += 0.5) {
    const double g = gain_db(std::sin(deg * kDeg), kKa, -20.0);
    EXPECT_LE(g, last + 1e-12) << deg << "°";
    last = g;
  }
}

TEST(BeamModel, AirAbsorptionAt20CAnd50PercentIsIso9613) {
  // ISO 9613-1 gives about 1.32 dB/m at 40 kHz, 20 °C, 50 % (SPEC §14).
  EXPECT_NEAR(air_absorption_db_per_m(40000.0, 20.0, 50.0), 1.32, 0.01);
  // Dry air absorbs less at 40 kHz, and higher frequencies lose more.
  EXPECT_LT(air_absorption_db_per_m(40000.0, 20.0, 5.0), air_absorption_db_per_m(40000.0, 20.0, 50.0));
  EXPECT_GT(air_absorption_db_per_m(60000.0, 20.0, 50.0), air_absorption_db_per_m(40000.0, 20.0, 50.0));
  EXPECT_NEAR(air_absorption_db_per_m(40000.0f, 20.0f, 50.0f), 1.32f, 0.011f);
}

TEST(BeamModel, R0CalibratedFromTheSectorsRangeAndCone) {
  const double alpha = air_absorption_db_per_m(40000.0, 20.0, 50.0);
  const double loss = -2.0 * gain_db(std::sin(15.0 * kDeg), kKa, -20.0);
  const double r0 = calibrated_r0(9.0, alpha, loss);
  EXPECT_NEAR(r0, 10.45, 0.02);  // SPEC §14 with the defaults
  // It solves its equation: a link both ends κ/2 off axis just reaches 9 m.
  const Link<double> link{kKa, -20.0, alpha, r0};
  EXPECT_NEAR(margin_db(link, 9.0, std::sin(15.0 * kDeg), std::sin(15.0 * kDeg)), 0.0, 1e-9);
  // No loss: R0 is the range itself; the float build agrees.
  EXPECT_NEAR(calibrated_r0(9.0, alpha, 0.0), 9.0, 1e-9);
  EXPECT_NEAR(calibrated_r0(9.0f, static_cast<float>(alpha), static_cast<float>(loss)), static_cast<float>(r0), 1e-3f);
}

TEST(BeamModel, MarginFallsWithDistanceAndOffAxis) {
  const Link<double> link{kKa, -20.0, 1.32, 10.45};
  EXPECT_NEAR(margin_db(link, 10.45, 0.0, 0.0), 0.0, 1e-12);
  EXPECT_GT(margin_db(link, 1.0, 0.0, 0.0), margin_db(link, 2.0, 0.0, 0.0));
  EXPECT_GT(margin_db(link, 3.0, 0.1, 0.0), margin_db(link, 3.0, 0.3, 0.0));
  EXPECT_GT(margin_db(link, 3.0, 0.0, 0.1), margin_db(link, 3.0, 0.0, 0.3));
}

// The hearing slack under the beam (Deployment::link_margin_db's `slack`): widened, a beacon
// hears p wherever it hears any point q near it (|q − p| at most the slack times min(1, s):
// the slant changes by at most |q − p| and each end's axis angle by at most |q − p| / s);
// narrowed, only where it hears all of them. Checked on random points against random q of a
// beacon on a wall, tilted, with 5 receivers, in the default link.
TEST(BeamModel, TheHearingSlackCoversEveryPointThatNearUnderTheBeam) {
  Deployment<double> d;
  d.hearing_model = HearingModel::kBeam;
  BeaconSite<double> b;
  b.id = 1;
  b.position_m = {0.0, 0.0};
  b.yaw_rad = 90.0 * kDeg;
  b.arc_rad = 112.5 * kDeg;
  b.transducers = 5;
  b.tilt_rad = 10.0 * kDeg;
  ASSERT_TRUE(d.add_beacon(b));
  const double slack = 0.035;
  unsigned state = 12345;
  auto uniform = [&](double lo, double hi) {
    state = state * 1103515245u + 12345u;
    return lo + (hi - lo) * static_cast<double>((state >> 8) & 0xFFFFFF) / 16777216.0;
  };
  int widened_more = 0, narrowed_less = 0, heard = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec2<double> p{uniform(-11.0, 11.0), uniform(-3.0, 11.0)};
    const double m = d.link_margin_db(0, p), wide = d.link_margin_db(0, p, slack),
                 narrow = d.link_margin_db(0, p, -slack);
    ASSERT_GE(wide, m) << p.x << ", " << p.y;
    ASSERT_LE(narrow, m) << p.x << ", " << p.y;
    heard += m >= 0.0;
    const double s = std::hypot(std::hypot(p.x, p.y), d.beacon(0).z_m - d.emitter_z_m);
    const double r = slack * std::min(1.0, s) * uniform(0.0, 1.0), a = uniform(-kPi, kPi);
    const Vec2<double> q{p.x + r * std::cos(a), p.y + r * std::sin(a)};
    const double mq = d.link_margin_db(0, q);
    widened_more += wide >= mq - 1e-9;
    narrowed_less += narrow <= mq + 1e-9;
  }
  EXPECT_EQ(widened_more, 20000);
  EXPECT_EQ(narrowed_less, 20000);
  EXPECT_GT(heard, 2000);
  EXPECT_LT(heard, 18000);
}

// Under the beam a root may lie beyond the arc (where the beacon still hears), not behind
// the beacon where nothing is heard; the sector's rule is the arc widened by its margin.
TEST(BeamModel, ARootMayLieWhereTheBeamHearsBeyondTheArc) {
  Deployment<double> d;
  BeaconSite<double> b;
  b.id = 1;
  b.yaw_rad = 90.0 * kDeg;
  ASSERT_TRUE(d.add_beacon(b));
  const LocalizerOptions<double> options;
  const Vec2<double> wide{3.0 * std::cos(30.0 * kDeg), 3.0 * std::sin(30.0 * kDeg)};  // 60° off the facing
  const Vec2<double> behind{0.0, -6.0};
  {
    const SiteModel<double, DefaultLimits> sites(d, options);
    EXPECT_FALSE(sites.in_arc(0, wide));
  }
  d.hearing_model = HearingModel::kBeam;
  const SiteModel<double, DefaultLimits> sites(d, options);
  EXPECT_TRUE(d.heard_ignoring_sight(0, wide));
  EXPECT_TRUE(sites.in_arc(0, wide));
  EXPECT_FALSE(d.heard_ignoring_sight(0, behind));
  EXPECT_FALSE(sites.in_arc(0, behind));
}

}  // namespace
}  // namespace sappo::core::beam
