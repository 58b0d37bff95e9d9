// Offline verification (docs/spec.md §11): a time-of-flight log replayed through the very
// localization core the robot runs (sappo::core::Localizer, built from the plan as the robot's
// sappo_deployment.h describes it), and the fixes compared with the truth.
#pragma once

#include "sappo/geometry/result.hpp"

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sappo/core/localizer.hpp"
#include "sappo/coverage/coverage.hpp"
#include "sappo/verification/logs.hpp"

namespace sappo::verification {

// The core's options a replay may change (docs/firmware.md), each starting at the core's own
// default; the rest follow the plan (localizer_options: its noise, humidity and HDOP limit).
struct VerifyOptions {
  core::RangeFilter filter = core::RangeFilter::kNone;
  double max_speed_mps = kCore.max_speed_mps;  // the robot's top speed, for gating
  int window = kCore.window;                   // moving average
  double ema_alpha = kCore.ema_alpha;
  double kalman_q_m2 = kCore.kalman_q_m2;
  double track_alpha = kCore.track_alpha;      // the range tracker's gains (gate and track filter)
  double track_beta = kCore.track_beta;
  double motion_accel_psd = kCore.motion_accel_psd;
  double motion_max_sigma_m = kCore.motion_max_sigma_m;  // 0: no fix withheld as uncertain
  double motion_late_share = kCore.motion_late_share;    // 0: every range taken for noise
  bool IsValid(geometry::FieldError* error) const;

 private:
  static inline const core::LocalizerOptions<double> kCore{};
};

// One cycle's outcome.
struct FixRecord {
  std::string robot;
  long long cycle = 0;
  double t_s = 0.0;
  core::FixStatus status = core::FixStatus::kTooFewReadings;
  double x = 0.0;
  double y = 0.0;
  double hdop = 0.0;
  int used = 0;
  bool settled = false;         // every used reading's filter had warmed up (core Fix::settled)
  int room = -1;                // the core's room of the fix, -1 when none
  // The burst came sooner after the robot's previous one than the quiet cycle allows: a wall
  // bounce of that one could still beat a beacon's direct path (core Localizer::quiet_delay_s).
  bool into_echoes = false;
  std::vector<int> beacons;     // plan indices of the readings the fix used
  bool usable() const {
    return status == core::FixStatus::kOk || status == core::FixStatus::kNotConverged;
  }
};

// Replays the log robot by robot, cycle by cycle, exactly as the robot would; or says why the
// plan does not fit the robot's header (and the robot could not run it).
geometry::Result<std::vector<FixRecord>> replay(const geometry::PlanFile& plan, const std::vector<LogRow>& log,
                                                const VerifyOptions& options);

struct ErrorStats {
  std::size_t fixes = 0;
  double mean = 0.0, p50 = 0.0, p90 = 0.0, p99 = 0.0, max = 0.0;
  double within_1cm = 0.0, within_2cm = 0.0;
  double rmse = 0.0;
  double crlb_rmse = 0.0;  // the Cramér–Rao bound at the true positions, as an RMSE
};

struct Verification {
  std::size_t cycles = 0;
  std::size_t fixes = 0;  // usable fixes
  std::map<std::string, std::size_t> statuses;  // cycles by outcome
  // The median time between a robot's bursts, and the spacing the plan keeps for a burst's
  // echoes to die out (min_cycle_ms).
  std::optional<double> median_cycle_ms;
  double min_cycle_ms = 0.0;
  // Bursts that came while a wall bounce of the one before could still reach a beacon ahead
  // of its direct path (FixRecord::into_echoes): under the seed's confirmation cycle an echo
  // then may be timed for a range (seed §11.1.2). More than 5 % of the cycles: echo_overlap()
  // (the plain confirmation cycle sends 45-99 % so; a quiet robot's log, replayed with another
  // filter than the robot's, up to 1.3 %).
  std::size_t bursts_into_echoes = 0;
  double into_echoes_share() const { return cycles ? static_cast<double>(bursts_into_echoes) / static_cast<double>(cycles) : 0.0; }
  bool echo_overlap() const { return into_echoes_share() > 0.05; }
  // With truth: every usable fix, and those whose true position the plan calls localizable.
  std::optional<ErrorStats> all;
  std::optional<ErrorStats> localizable;
  // Of those, the settled fixes: each reading had been through its filter settle_readings
  // times (with a filter; without one every fix is settled). What a robot standing at a point
  // sees once its filters have warmed up, not in the first bursts after it was put there.
  std::optional<ErrorStats> settled;
  struct Room {
    std::string id;
    ErrorStats stats;  // usable fixes whose true position is in the room (every room, 0 fixes too)
  };
  std::vector<Room> rooms;
  std::vector<double> errors;  // per record (NaN where unusable or no truth), for maps
  std::vector<double> truth_x, truth_y;
  std::vector<int> truth_localizable;  // 1 where the plan calls the true position localizable
};

// Statistics against a truth path (interpolated at each fix's time). The coverage grid is the
// plan's own (all beacons, final cell), which says where the plan calls a point localizable.
Verification evaluate_fixes(const geometry::PlanFile& plan, const coverage::Scene& scene,
                            const coverage::CoverageGrid& grid, const std::vector<FixRecord>& fixes,
                            const std::vector<PathPoint>* truth);

std::string status_name(core::FixStatus status);
std::string positions_csv(const std::vector<FixRecord>& fixes, const Verification& v);
// docs/spec.md §11 JSON (stable key order) and a readable summary.
std::string verification_json(const Verification& v);
std::string verification_text(const Verification& v, const std::string& filter);
// The line verification_text() adds when v.echo_overlap(), for a caller that prints JSON.
std::string echo_overlap_warning(const Verification& v);

}  // namespace sappo::verification
