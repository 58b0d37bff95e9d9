// The core's models one by one: speed of sound, ranging, apothems (seed §12), circles and
// least squares (§11.2), filters (§13), against the formulas and the seed's figures.
#include <gtest/gtest.h>

#include <cmath>

#include "sappo/core/core.hpp"

namespace sappo::core {
namespace {

constexpr double kDeg = kPi<double> / 180.0;

// ---- speed of sound -------------------------------------------------------------------------

TEST(SpeedOfSound, MatchesTheFormulaAt0And20And30C) {
  // c = 331.3·sqrt(1 + T/273.15), evaluated by hand.
  EXPECT_NEAR(speed_of_sound(0.0), 331.3, 1e-12);
  EXPECT_NEAR(speed_of_sound(20.0), 331.3 * std::sqrt(293.15 / 273.15), 1e-12);
  EXPECT_NEAR(speed_of_sound(20.0), 343.2146, 1e-4);
  EXPECT_NEAR(speed_of_sound(30.0), 349.0194, 1e-4);
  // The float build agrees to the precision a float has.
  EXPECT_NEAR(speed_of_sound(20.0f), 343.2146f, 2e-4f);
}

TEST(SpeedOfSound, HumidityScalesTheDryFormulaByCramersRatio) {
  EXPECT_NEAR(speed_of_sound(20.0, 0.0), speed_of_sound(20.0), 1e-12);
  // Cramer (1993) at 20 °C, 101.325 kPa: 343.359 m/s dry, 343.987 m/s at 50 % (NPL's
  // calculator gives 343.99); the ratio applied to SPEC §2's 343.215.
  EXPECT_NEAR(cramer_speed_of_sound(20.0, 50.0), 343.987, 2e-3);
  EXPECT_NEAR(speed_of_sound(20.0, 50.0), 343.8416, 1e-3);
  EXPECT_GT(speed_of_sound(30.0, 90.0), speed_of_sound(30.0, 10.0));
}

// ---- ranging ------------------------------------------------------------------------------------

TEST(Ranging, TwentyFiveMicrosecondsOfJitterAre8Point6Millimetres) {
  // SPEC §12, seed §13.
  EXPECT_NEAR(slant_from_flight_m(25.0, 0.0, 343.0), 0.008575, 1e-9);
  EXPECT_NEAR(slant_from_flight_m(1025.0, 1000.0, 343.0), 0.008575, 1e-9);  // latency first
}

TEST(Ranging, HeightProjectionIsEquation14) {
  double b = -1;
  ASSERT_TRUE(project_to_floor(4.0, 0.25, &b));
  EXPECT_NEAR(b, std::sqrt(16.0 - 0.0625), 1e-12);
  EXPECT_FALSE(project_to_floor(0.2, 0.25, &b));  // shorter than the height difference
  EXPECT_EQ(b, 0.0);
  // The inverse model gives the flight back.
  const double c = speed_of_sound(20.0);
  const double tof = flight_from_horizontal_us(3.0, 0.25, 40.0, c);
  ASSERT_TRUE(project_to_floor(slant_from_flight_m(tof, 40.0, c), 0.25, &b));
  EXPECT_NEAR(b, 3.0, 1e-12);
}

// ---- apothems (seed §12) -----------------------------------------------------------------------

TEST(Apothem, Equations20And21ForTheSeedsRings) {
  // RODI: 8 sides of 45 mm; DANI: 12. r = l / (2 sin(180°/n)), a = sqrt(r² − (l/2)²).
  EXPECT_NEAR(polygon_circumradius(8, 0.045), 0.0587953, 1e-7);
  EXPECT_NEAR(polygon_apothem(8, 0.045), 0.0543198, 1e-7);
  EXPECT_NEAR(polygon_circumradius(12, 0.045), 0.0869333, 1e-7);
  EXPECT_NEAR(polygon_apothem(12, 0.045), 0.0839711, 1e-7);
  // The beacon: one 45 mm face per 22.5°, a 16-sided polygon.
  EXPECT_NEAR(ReceiverArray<double>{}.apothem(), 0.1131151, 1e-7);
  EXPECT_EQ(polygon_apothem(0, 0.045), 0.0);  // a point emitter
  EXPECT_EQ((RingGeometry<double>{0, 0.045, 0.0}.mean_apothem()), 0.0);
}

// Seed eqs. 22-25 as corrected: c = r + d/2 is the distance to the vertex on the axis the
// halves move along; the emitter on the side next to it is at the law-of-cosines distance
// from the centre, with the half interior angle (180° − w)/2 at that vertex, w = 360°/n:
// a = sqrt(b² + c² − 2bc·cos((180° − w)/2)) = sqrt(b² + c² − 2bc·sin(w/2)).
double modified_apothem_eq25(int sides, double side, double gap) {
  const double c = polygon_circumradius(sides, side) + gap / 2;   // eq. 22
  const double b = side / 2;                                      // eq. 23
  const double w = 2 * kPi<double> / sides;                       // eq. 24
  return std::sqrt(b * b + c * c - 2 * b * c * std::sin(w / 2));  // eq. 25
}

TEST(Apothem, ModifiedApothemsFollowTheCorrectedEquation25) {
  for (int sides : {8, 12}) {
    for (double gap : {0.0, 0.01, 0.03}) {
      const RingGeometry<double> ring{sides, 0.045, gap};
      // The emitter beside the vertex at 90° (the halves move along the robot's y axis).
      const int k = sides / 4 - 1;
      EXPECT_NEAR(ring.emitter_normal_rad(k), kPi<double> / 2 - kPi<double> / sides, 1e-12);
      EXPECT_NEAR(ring.modified_apothem(k), modified_apothem_eq25(sides, 0.045, gap), 1e-12)
          << sides << " sides, gap " << gap;
      // The ring is symmetric about both axes: each quarter has sides/4 apothems.
      for (int j = 0; j < sides; ++j) {
        EXPECT_NEAR(ring.modified_apothem(j), ring.modified_apothem(sides - 1 - j), 1e-12);
        EXPECT_NEAR(ring.modified_apothem(j), ring.modified_apothem((sides / 2 + j) % sides), 1e-12);
      }
      if (gap == 0.0) {
        for (int j = 0; j < sides; ++j) EXPECT_NEAR(ring.modified_apothem(j), ring.apothem(), 1e-12);
      } else {
        EXPECT_GT(ring.modified_apothem(k), ring.modified_apothem(0));
        EXPECT_GT(ring.mean_apothem(), ring.apothem());
      }
    }
  }
  // SPEC §13's form, cos(w/2), does not even reduce to eq. 20 without a gap.
  const double r = polygon_circumradius(8, 0.045);
  const double printed = std::sqrt(0.0225 * 0.0225 + r * r - 2 * 0.0225 * r * std::cos(kPi<double> / 8));
  EXPECT_GT(std::fabs(printed - polygon_apothem(8, 0.045)), 0.01);
}

TEST(Apothem, FacingEmitterIsTheNearestNormal) {
  const RingGeometry<double> ring{12, 0.045, 0.0};
  EXPECT_EQ(ring.facing_emitter(0.01), 0);
  EXPECT_EQ(ring.facing_emitter(29.9 * kDeg), 0);
  EXPECT_EQ(ring.facing_emitter(30.1 * kDeg), 1);
  EXPECT_EQ(ring.facing_emitter(-0.01), 11);
  EXPECT_EQ(ring.facing_emitter(2 * kPi<double> + 0.01), 0);
}

TEST(Apothem, CorrectionErrorIsAbout2mmAt15DegreesAnd4m) {
  // Seed fig. 44: RODI's ring (8 × 45 mm), the path 15° off the emitter's apothem, centres
  // 4 m apart, the beacon's receiver aligned: the corrected distance is 1.9 mm long.
  const double a = polygon_apothem(8, 0.045);
  const double e = apothem_correction_error(a, 0.0, 4.0, 15 * kDeg, 0.0);
  EXPECT_NEAR(e, 0.0019, 0.0002);
  // Exactly: a(1 − cos w) plus the path's own bend, by the law of cosines.
  const double w = 15 * kDeg;
  const double measured = std::hypot(4.0 - a * std::cos(w), a * std::sin(w));
  EXPECT_NEAR(e, measured + a - 4.0, 1e-15);
  // DANI's larger ring (12 × 45 mm) gives 2.9 mm; no deviation gives none.
  EXPECT_NEAR(apothem_correction_error(polygon_apothem(12, 0.045), 0.0, 4.0, w, 0.0), 0.00292, 0.00002);
  EXPECT_NEAR(apothem_correction_error(a, 0.113, 4.0, 0.0, 0.0), 0.0, 1e-15);
  // The error never makes the distance short (triangle inequality).
  for (double dev = -30; dev <= 30; dev += 5) {
    EXPECT_GE(apothem_correction_error(a, 0.113, 4.0, dev * kDeg, 0.5 * dev * kDeg), -1e-15);
  }
}

TEST(Apothem, CorrectionErrorBarelyDependsOnDistance) {
  // Seed fig. 45: at 15°, the error changes by about half a millimetre over distance and is
  // constant beyond 1.5 m.
  const double a = polygon_apothem(8, 0.045);
  const double w = 15 * kDeg;
  double previous = apothem_correction_error(a, 0.0, 0.3, w, 0.0);
  for (double d = 0.5; d <= 9.0; d += 0.5) {
    const double e = apothem_correction_error(a, 0.0, d, w, 0.0);
    EXPECT_LT(e, previous);  // shrinking with distance
    previous = e;
  }
  EXPECT_LT(apothem_correction_error(a, 0.0, 0.3, w, 0.0) - apothem_correction_error(a, 0.0, 9.0, w, 0.0), 0.0006);
  EXPECT_LT(apothem_correction_error(a, 0.0, 1.5, w, 0.0) - apothem_correction_error(a, 0.0, 9.0, w, 0.0), 0.0001);
}

TEST(Apothem, ShortestFlightPicksTheNearestPairAndMatchesTheErrorModel) {
  // A point receiver 4 m away on the bearing 7.5°: RODI's nearest emitter faces 22.5°, 15° off.
  const RingGeometry<double> ring{8, 0.045, 0.0};
  const ReceiverArray<double> point{16, 0.0};
  const Vec2<double> beacon = 4.0 * unit_vector(7.5 * kDeg);
  const double flight =
      shortest_flight_m(ring, Vec2<double>{}, 0.0, 1.45, point, beacon, 1.45, 0.0, 2 * kPi<double>, 1);
  EXPECT_NEAR(flight + ring.apothem() - 4.0, apothem_correction_error(ring.apothem(), 0.0, 4.0, 15 * kDeg, 0.0), 1e-12);
  // With heights, the slant: projecting it (eq. 14) gives the same horizontal flight.
  const double slant = shortest_flight_m(ring, Vec2<double>{}, 0.0, 1.45, point, beacon, 1.70, 0.0, 2 * kPi<double>, 1);
  double b = 0;
  ASSERT_TRUE(project_to_floor(slant, 0.25, &b));
  EXPECT_NEAR(b, flight, 1e-12);
}

TEST(Apothem, ProjectedApothemsFollowTheFlightAtAnyHeadingAndBearing) {
  // The seed's ring (12 sides of 45 mm) and a 90° beacon of four receivers, 1.5 to 8 m apart
  // at bearings over the arc and 10° past it, the robot's heading unknown: the core's model
  // (centre distance less both apothems as projected, Deployment::model_floor_distance_m)
  // against the real flight (shortest_flight_m), averaged over the headings. The plain sum of
  // the apothems misses it by up to 3.4 mm between two receivers, and by 1 mm even where a
  // receiver faces the robot squarely; the projections leave a few tenths of a millimetre.
  Deployment<double> d;
  BeaconSite<double> b;
  b.id = 1;
  b.position_m = {0.0, 0.0};
  b.yaw_rad = 0.0;
  const char* why = nullptr;
  ASSERT_TRUE(d.add_beacon(b, &why)) << why;
  const double dh = b.z_m - d.emitter_z_m;
  const double ring = d.ring.mean_projected_apothem();
  EXPECT_NEAR(ring, d.ring.apothem() * std::sin(kPi<double> / 12) / (kPi<double> / 12), 1e-15);
  EXPECT_NEAR(d.ring.apothem() - ring, 0.00096, 0.00001);  // 0.96 mm
  double worst_plain = 0, worst_projected = 0, worst_beyond = 0;
  for (double r : {1.5, 4.0, 8.0}) {
    for (double bearing = -55.0; bearing <= 55.0; bearing += 2.5) {
      const Vec2<double> p = r * unit_vector(bearing * kDeg);
      double flight = 0;
      const int headings = 720;
      for (int k = 0; k < headings; ++k) {
        double floor = 0;  // the flight's part on the floor (eq. 14)
        ASSERT_TRUE(
            project_to_floor(shortest_flight_m(d.ring, p, 2 * kPi<double> * k / headings, d.emitter_z_m, d.receivers,
                                               b.position_m, b.z_m, b.yaw_rad, b.arc_rad, b.transducers),
                             dh, &floor));
        flight += floor / headings;
      }
      const double plain = std::abs(r - d.ring.apothem() - d.receivers.apothem() - flight);
      const double projected = std::abs(d.model_floor_distance_m(0, p, ring, 10 * kDeg) - flight);
      if (std::abs(bearing) <= 45.0) {
        worst_plain = std::max(worst_plain, plain);
        worst_projected = std::max(worst_projected, projected);
      } else {
        worst_beyond = std::max(worst_beyond, projected);
      }
    }
  }
  // Measured: plain 3.4 mm; projected 0.24 mm at 1.5 m, 0.08 mm at 4 m; 0.66 mm past the arc.
  EXPECT_GT(worst_plain, 0.003);
  EXPECT_LT(worst_projected, 0.0003);
  EXPECT_LT(worst_beyond, 0.001);
  // A receiver that faces the robot squarely projects its whole apothem; one 11.25° off (between
  // two receivers) a·cos 11.25°; beyond the arc the deviation stops at half a receiver plus
  // the margin.
  const ReceiverArray<double>& a = d.receivers;
  EXPECT_NEAR(a.projected_apothem(0.0, kPi<double> / 2, 4, 11.25 * kDeg, 0.1745), a.apothem(), 1e-15);
  EXPECT_NEAR(a.projected_apothem(0.0, kPi<double> / 2, 4, 0.0, 0.1745), a.apothem() * std::cos(11.25 * kDeg), 1e-15);
  EXPECT_NEAR(a.projected_apothem(0.0, kPi<double> / 2, 4, 170 * kDeg, 10 * kDeg), a.apothem() * std::cos(21.25 * kDeg),
              1e-15);
  // With the heading known: the emitter that reaches farthest towards the beacon.
  EXPECT_NEAR(d.ring.projected_apothem(15 * kDeg), d.ring.apothem(), 1e-15);  // emitter 0 faces 15°
  EXPECT_NEAR(d.ring.projected_apothem(0.0), d.ring.apothem() * std::cos(15 * kDeg), 1e-15);
}

// ---- circles ------------------------------------------------------------------------------------

TEST(Circles, TwoRootsLeftThenRight) {
  const auto ci = intersect_circles(Vec2<double>{0, 0}, 5.0, Vec2<double>{8, 0}, 5.0);
  ASSERT_EQ(ci.kind, CircleCase::kTwoPoints);
  EXPECT_NEAR(ci.roots[0].x, 4, 1e-12);
  EXPECT_NEAR(ci.roots[0].y, 3, 1e-12);  // left of c1 → c2
  EXPECT_NEAR(ci.roots[1].x, 4, 1e-12);
  EXPECT_NEAR(ci.roots[1].y, -3, 1e-12);
  EXPECT_EQ(ci.gap_m, 0.0);
}

TEST(Circles, TangentApartNestedConcentric) {
  auto ci = intersect_circles(Vec2<double>{1, 1}, 4.0, Vec2<double>{9, 1}, 4.0);
  EXPECT_EQ(ci.kind, CircleCase::kTangent);
  EXPECT_NEAR(ci.roots[0].x, 5, 1e-12);
  EXPECT_NEAR(ci.roots[1].y, 1, 1e-12);
  // Nearly tangent, within the tolerance: one root.
  ci = intersect_circles(Vec2<double>{0, 0}, 4.0001, Vec2<double>{8, 0}, 4.0001, 0.05);
  EXPECT_EQ(ci.kind, CircleCase::kTangent);
  // Apart by 0.2 m: the middle of the gap.
  ci = intersect_circles(Vec2<double>{0, 0}, 3.0, Vec2<double>{8, 0}, 4.8);
  EXPECT_EQ(ci.kind, CircleCase::kApart);
  EXPECT_NEAR(ci.gap_m, 0.2, 1e-12);
  EXPECT_NEAR(ci.roots[0].x, 3.1, 1e-12);
  // One inside the other, 1 m short of touching, on both sides.
  ci = intersect_circles(Vec2<double>{0, 0}, 5.0, Vec2<double>{1, 0}, 3.0);
  EXPECT_EQ(ci.kind, CircleCase::kNested);
  EXPECT_NEAR(ci.gap_m, 1.0, 1e-12);
  EXPECT_NEAR(ci.roots[0].x, 4.5, 1e-12);
  ci = intersect_circles(Vec2<double>{0, 0}, 3.0, Vec2<double>{1, 0}, 5.0);
  EXPECT_NEAR(ci.roots[0].x, -3.5, 1e-12);
  ci = intersect_circles(Vec2<double>{2, 2}, 3.0, Vec2<double>{2, 2}, 3.0);
  EXPECT_EQ(ci.kind, CircleCase::kConcentric);
}

TEST(Circles, FloatTangentCirclesTouchBetweenTheCentres) {
  // Two beacons 4.743 m apart and a robot midway on their line: in float the distance's root
  // rounds to the sum of the ranges while its square exceeds the sum's. That is a touch (or a
  // gap of nothing), midway, and never "nested" with the first centre for its root.
  const Vec2<float> c1{4.0f, 6.5f}, c2{8.5f, 5.0f};
  const float r = 2.371708f;
  const auto ci = intersect_circles(c1, r, c2, r);
  ASSERT_NE(ci.kind, CircleCase::kNested);
  EXPECT_NEAR(ci.roots[0].x, 6.25f, 1e-4f);
  EXPECT_NEAR(ci.roots[0].y, 5.75f, 1e-4f);
}

TEST(Circles, FloatKeepsMillimetresFarFromTheOrigin) {
  // Relative to c1 and with h² = (r − a)(r + a): exact-ish in float 1 km from the origin.
  const Vec2<float> c1{1000.0f, 1000.0f}, c2{1008.0f, 1000.0f};
  const auto ci = intersect_circles(c1, 5.0f, c2, 5.0f);
  ASSERT_EQ(ci.kind, CircleCase::kTwoPoints);
  EXPECT_NEAR(ci.roots[0].x, 1004.0f, 1e-3f);
  EXPECT_NEAR(ci.roots[0].y, 1003.0f, 1e-3f);
}

// ---- least squares ------------------------------------------------------------------------------

TEST(LeastSquares, ClosedFormStartIsExactForThreeNoiselessRanges) {
  const Vec2<double> p{2.3, 1.7};
  RangeObservation<double> obs[3] = {{{0, 0}, 0, 1}, {{6, 0}, 0, 1}, {{0, 5}, 0, 1}};
  for (auto& o : obs) o.range_m = norm(p - o.beacon);
  Vec2<double> x;
  double cond = 0;
  ASSERT_TRUE(linearized_position(obs, 3, &x, &cond));
  EXPECT_NEAR(x.x, p.x, 1e-12);
  EXPECT_NEAR(x.y, p.y, 1e-12);
  EXPECT_GT(cond, 0.1);
  // From a poor start, LM converges to it and reports the Cramér-Rao covariance.
  x = {5, 4};
  const auto s = solve_ranges(obs, 3, &x);
  EXPECT_EQ(s.status, SolverStatus::kConverged);
  EXPECT_TRUE(s.usable());
  EXPECT_NEAR(x.x, p.x, 1e-9);
  EXPECT_NEAR(x.y, p.y, 1e-9);
  EXPECT_LT(s.final_cost, 1e-18);
  EXPECT_GT(s.initial_cost, s.final_cost);
  Sym2<double> cov;
  ASSERT_TRUE(range_covariance(obs, 3, p, &cov));
  EXPECT_NEAR(s.covariance.xx, cov.xx, 1e-9);
  EXPECT_NEAR(s.covariance.yy, cov.yy, 1e-9);
}

TEST(LeastSquares, CollinearBeaconsHaveNoClosedFormStart) {
  RangeObservation<double> obs[3] = {{{0, 0}, 3, 1}, {{3, 0}, 3, 1}, {{6, 0}, 4, 1}};
  Vec2<double> x;
  EXPECT_FALSE(linearized_position(obs, 3, &x));
  // But least squares from a side converges on that side.
  x = {2, 2};
  const auto s = solve_ranges(obs, 3, &x);
  EXPECT_TRUE(s.usable());
  EXPECT_GT(x.y, 0);
}

TEST(LeastSquares, OptionsNameTheBrokenRule) {
  SolverOptions<double> o;
  const char* why = nullptr;
  EXPECT_TRUE(o.IsValid(&why));
  EXPECT_EQ(why, nullptr);
  o.max_iterations = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_STREQ(why, "max_iterations: must be >= 1");
}

// ---- filters (seed §13) -------------------------------------------------------------------------

TEST(Filters, MovingAverageIsEquation26) {
  MovingAverage<double, 8> ma(3);
  const double in[] = {1, 2, 3, 4, 5, 10};
  const double out[] = {1, 1.5, 2, 3, 4, 19.0 / 3};
  for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(ma.update(in[i]), out[i]) << i;
  ma.set_window(100);  // clamped to the storage
  EXPECT_EQ(ma.window(), 8);
  EXPECT_EQ(ma.count(), 0);
}

TEST(Filters, EmaIsEquation27) {
  Ema<double> ema(0.5);
  EXPECT_DOUBLE_EQ(ema.update(1), 1);     // S(0) = Y(0)
  EXPECT_DOUBLE_EQ(ema.update(2), 1.5);   // ½·2 + ½·1
  EXPECT_DOUBLE_EQ(ema.update(3), 2.25);  // ½·3 + ½·1.5
  ema.reset();
  EXPECT_DOUBLE_EQ(ema.update(7), 7);
}

TEST(Filters, KalmanIsEquations28To32WithTheCorrectedGain) {
  // q = 0.01, r = 1. By hand:
  //  z=1: x = 1, P = r = 1, then P = 1.01
  //  z=2: K = 1.01/2.01 = 0.502488; x = 1 + K·1 = 1.502488; P = (1−K)·1.01 + q = 0.512488
  //  z=3: K = 0.512488/1.512488 = 0.338838; x = 2.009901; P = 0.348838
  //  z=2: K = 0.258621; x = 2.007340; P = 0.268621
  ScalarKalman<double> kf(0.01, 1.0);
  EXPECT_DOUBLE_EQ(kf.update(1), 1);
  EXPECT_NEAR(kf.variance(), 1.01, 1e-12);
  EXPECT_NEAR(kf.update(2), 1.5024875621890548, 1e-12);
  EXPECT_NEAR(kf.gain(), 0.5024875621890548, 1e-12);
  EXPECT_NEAR(kf.update(3), 2.00990099009901, 1e-12);
  EXPECT_NEAR(kf.gain(), 0.33883753823887375, 1e-12);
  EXPECT_NEAR(kf.update(2), 2.0073403874212583, 1e-12);
  EXPECT_NEAR(kf.variance(), 0.2686208704528922, 1e-12);
  // The seed's printed gain, P/(P − r), would be negative here: the corrected one is in (0, 1).
  EXPECT_GT(kf.gain(), 0.0);
  EXPECT_LT(kf.gain(), 1.0);
}

// ---- plane geometry -----------------------------------------------------------------------------

TEST(Geometry, PolygonAndArcTests) {
  const Vec2<double> l_shape[6] = {{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {0, 3}};
  EXPECT_TRUE(inside_polygon(l_shape, 6, Vec2<double>{0.5, 2.5}));
  EXPECT_TRUE(inside_polygon(l_shape, 6, Vec2<double>{3.5, 0.5}));
  EXPECT_FALSE(inside_polygon(l_shape, 6, Vec2<double>{2, 2}));
  EXPECT_FALSE(inside_polygon(l_shape, 6, Vec2<double>{-1, 0.5}));
  const ArcTest<double> quarter(45 * kDeg, 90 * kDeg);  // a corner beacon
  EXPECT_TRUE(quarter.contains({1, 1}));
  EXPECT_TRUE(quarter.contains({1, 0}));  // boundary
  EXPECT_FALSE(quarter.contains({1, -0.01}));
  EXPECT_FALSE(quarter.contains({-1, -1}));
  const ArcTest<double> wide(90 * kDeg, 270 * kDeg);  // -45° .. 225°
  EXPECT_TRUE(wide.contains({-1, -0.5}));
  EXPECT_TRUE(wide.contains({1, -0.9}));
  EXPECT_FALSE(wide.contains({0.5, -1}));
  EXPECT_TRUE(ArcTest<double>(0, 2 * kPi<double>).contains({0, -1}));
}

}  // namespace
}  // namespace sappo::core
