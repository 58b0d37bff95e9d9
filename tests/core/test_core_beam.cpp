// The beam link model's formulas (SPEC §14) against values computed another way: J1 by its
// integral, the spec's hand figures for G, α_air and R0, and the float build against double.
#include <gtest/gtest.h>

#include <cmath>

#include "sappo/core/beam.hpp"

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

}  // namespace
}  // namespace sappo::core::beam
