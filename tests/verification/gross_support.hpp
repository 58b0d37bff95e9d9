// What the gross-error tests (issue 34) share: the layouts, every filter, and the robot's core in
// float over a log, as the robot runs it.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "plans.hpp"
#include "sappo/core/core.hpp"
#include "sappo/firmware_config/deployment.hpp"
#include "sappo/geometry/plan_file.hpp"
#include "sappo/verification/logs.hpp"
#include "sappo/verification/verify.hpp"
#include "support.hpp"

namespace sappo::test {

// A usable fix further than this from the truth is a gross error (the test's own threshold,
// the one the issue names; verify's kGrossError_m is the same figure, by its own definition).
inline constexpr double kGross_m = 0.25;

inline const std::vector<core::RangeFilter>& every_filter() {
  static const std::vector<core::RangeFilter> filters = {core::RangeFilter::kNone,   core::RangeFilter::kMovingAverage,
                                                         core::RangeFilter::kMedian, core::RangeFilter::kEma,
                                                         core::RangeFilter::kKalman, core::RangeFilter::kTrack,
                                                         core::RangeFilter::kMotion};
  return filters;
}

// The example house with its example beacons ("example"), or one of the plans `sappo plan`
// made of it, kept in tests/data/mirror (docs/verify.md says how): "rooms" (room by room),
// "house" (--house) and "budget" (--house --budget 12: the most two-beacon floor).
inline geometry::PlanFile layout(const std::string& name) {
  if (name == "example") return example_plan();
  const std::string path = data_path("mirror/" + name + ".plan.json");
  auto loaded = geometry::load_plan(path);
  if (!loaded.ok()) {
    ADD_FAILURE() << path << ": " << loaded.error->str();
    return {};
  }
  return *loaded.value;
}

// One cycle's outcome: when, whether usable, where.
struct CycleFix {
  long long cycle = 0;
  double t_s = 0.0;
  bool usable = false;
  double x = 0.0, y = 0.0;
};

// SPEC §3's "b hears p" but for line of sight: the slant within range, the bearing within the
// arc (inclusive), both vertical cones. From the definition, for logs the tests write.
inline bool hears_in_the_open(const geometry::Beacon& b, const geometry::SystemParams& sys, double x, double y) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  const double d = std::hypot(x - b.x, y - b.y);
  const double dh = b.z - sys.emitter_height_m;
  if (std::hypot(d, dh) > b.range_m) return false;
  const double off = std::remainder(std::atan2(y - b.y, x - b.x) - b.yaw_deg * kDeg, 2.0 * 180.0 * kDeg);
  if (std::abs(off) > b.arc_deg * kDeg / 2) return false;
  const double elevation = std::atan2(dh, d);
  return std::abs(elevation - b.tilt_deg * kDeg) <= b.cone_deg * kDeg / 2 &&
         std::abs(elevation - sys.emitter_tilt_deg * kDeg) <= sys.emitter_cone_deg * kDeg / 2;
}

// The robot's options in float: the plan's noise, humidity and HDOP limit (as its header has
// them), the rest the core's defaults.
inline core::LocalizerOptions<float> robot_options(const geometry::PlanFile& plan, core::RangeFilter filter) {
  const core::LocalizerOptions<double> host = firmware_config::localizer_options(plan);
  core::LocalizerOptions<float> options;
  options.sigma_range_m = static_cast<float>(host.sigma_range_m);
  options.humidity_pct = static_cast<float>(host.humidity_pct);
  options.max_hdop = static_cast<float>(host.max_hdop);
  options.filter = filter;
  return options;
}

// The tool's replay (double), as `sappo verify` runs it.
inline std::vector<CycleFix> replay_double(const geometry::PlanFile& plan,
                                           const std::vector<verification::LogRow>& rows, core::RangeFilter filter) {
  verification::VerifyOptions options;
  options.filter = filter;
  std::vector<CycleFix> out;
  const auto replayed = verification::replay(plan, rows, options);
  EXPECT_TRUE(replayed.ok()) << replayed.error->str();
  if (!replayed.ok()) return out;
  for (const verification::FixRecord& f : *replayed.value) out.push_back({f.cycle, f.t_s, f.usable(), f.x, f.y});
  return out;
}

// The robot's core: float, its tables filled from the plan (firmware_config::build_deployment,
// as the robot's header holds them), the plan's noise, humidity and HDOP limit, one cycle per
// log cycle in the log's order.
inline std::vector<CycleFix> replay_float(const geometry::PlanFile& plan, const std::vector<verification::LogRow>& rows,
                                          core::RangeFilter filter) {
  using Limits = firmware_config::HostLimits;
  std::vector<CycleFix> out;
  auto deployment = std::make_unique<firmware_config::RobotDeployment>();
  if (auto error = firmware_config::build_deployment(plan, deployment.get())) {
    ADD_FAILURE() << error->str();
    return out;
  }
  auto localizer = std::make_unique<core::Localizer<float, Limits>>(*deployment, robot_options(plan, filter));
  auto fix = std::make_unique<core::Fix<float, Limits>>();
  std::vector<core::Reading<float>> readings;
  for (std::size_t i = 0; i < rows.size();) {
    readings.clear();
    std::size_t j = i;
    for (; j < rows.size() && rows[j].cycle == rows[i].cycle; ++j) {
      readings.push_back(
          {rows[j].beacon, static_cast<float>(rows[j].tof_us), static_cast<float>(rows[j].temperature_c)});
    }
    localizer->update({static_cast<float>(rows[i].t_s), readings.data(), static_cast<int>(readings.size())}, fix.get());
    out.push_back({rows[i].cycle, rows[i].t_s, fix->usable(), static_cast<double>(fix->position.x),
                   static_cast<double>(fix->position.y)});
    i = j;
  }
  return out;
}

// The gross errors of a replay against the truth, and the worst, described.
struct Gross {
  long fixes = 0, gross = 0;
  double worst_m = 0.0;
  std::string worst;
};

template <class Truth>
Gross gross_errors(const std::vector<CycleFix>& fixes, Truth truth_at) {
  Gross g;
  for (const CycleFix& f : fixes) {
    if (!f.usable) continue;
    ++g.fixes;
    const verification::PathPoint at = truth_at(f);
    const double e = std::hypot(f.x - at.x, f.y - at.y);
    if (e > kGross_m) ++g.gross;
    if (e > g.worst_m) {
      g.worst_m = e;
      char buf[200];
      std::snprintf(buf, sizeof buf, "cycle %lld (t %.2f s): fix (%.3f, %.3f), truth (%.3f, %.3f), %.3f m off", f.cycle,
                    f.t_s, f.x, f.y, at.x, at.y, e);
      g.worst = buf;
    }
  }
  return g;
}

}  // namespace sappo::test
