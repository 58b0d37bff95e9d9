// Offline verification (docs/spec.md §11): a time-of-flight log replayed through the very
// localization core the robot runs (sappo::core::Localizer, built from the plan as the robot's
// sappo_deployment.h describes it), and the fixes compared with the truth.
#pragma once

#include "sappo/geometry/result.hpp"

#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sappo/core/localizer.hpp"
#include "sappo/firmware_config/deployment.hpp"
#include "sappo/coverage/coverage.hpp"
#include "sappo/verification/logs.hpp"

namespace sappo::verification {

// The core's options a replay may change (docs/firmware.md), each starting at the core's own
// default; the rest follow the plan (localizer_options: its noise, humidity and HDOP limit).
struct VerifyOptions {
  core::RangeFilter filter = core::RangeFilter::kNone;
  // The radio zones' size, as `sappo firmware --zone-beacons` made them (2..254).
  int zone_max_beacons = firmware_config::kMaxBeacons;
  double max_speed_mps = kCore.max_speed_mps;  // the robot's top speed, for gating
  int window = kCore.window;                   // moving average
  double ema_alpha = kCore.ema_alpha;
  double kalman_q_m2 = kCore.kalman_q_m2;
  double track_alpha = kCore.track_alpha;  // the range tracker's gains (gate and track filter)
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
  bool settled = false;  // every used reading's filter had warmed up (core Fix::settled)
  int room = -1;         // the core's room of the fix, -1 when none
  // The burst came sooner after the robot's previous one than the quiet cycle allows: a wall
  // bounce of that one could still beat a beacon's direct path (core Localizer::quiet_delay_s).
  bool into_echoes = false;
  std::vector<int> beacons;  // plan indices of the readings the fix used
  bool usable() const { return status == core::FixStatus::kOk || status == core::FixStatus::kNotConverged; }
};

// The robot's localizer over the plan's radio zones, as its header has it: in a house of one
// zone (at most FirmwareOptions::zone_max_beacons beacons) the core over the whole plan; in a
// house of several, sappo_deployment::Zones<T> (firmware_config/templates/robot_zones.hpp):
// it listens to one zone's channel, so it hears only that zone's table's beacons, localizes
// with that table, moves to another zone when a usable fix lies in one of its rooms, and,
// lost for kZoneSearchCycles bursts, tries the next zone. It starts in zone 0, as the robot
// does at power-up.
class Robot;
class RadioHouse {
 public:
  // The plan's zones for `zone_max_beacons` (sappo firmware --zone-beacons), or why the plan
  // does not fit the robot's header.
  static geometry::Result<std::shared_ptr<const RadioHouse>> make(const geometry::PlanFile& plan, int zone_max_beacons);
  ~RadioHouse();
  std::size_t zones() const;
  // The table (and so the sites) of the zone where plan beacon i is mounted, and its index in it.
  const firmware_config::HostDeployment& home_table(int beacon, int* index) const;
  struct Impl;
  std::unique_ptr<Impl> impl;
};
inline constexpr int kZoneSearchCycles = 20;  // SAPPO_ZONE_SEARCH_CYCLES (firmware_config/src/robot_header.cpp)

class Robot {
 public:
  Robot(std::shared_ptr<const RadioHouse> house, const core::LocalizerOptions<double>& options);
  ~Robot();
  // One burst's readings (plan indices); those the zone's channel does not carry are left out.
  // *fix_beacons: the plan indices of the readings the fix used.
  void update(double t_s, const LogRow* rows, std::size_t count, firmware_config::HostFix* fix,
              std::vector<int>* fix_beacons);
  firmware_config::HostLocalizer& localizer() { return *localizer_; }
  int zone() const { return zone_; }
  std::size_t zone_switches() const { return switches_; }
  std::size_t unheard() const { return unheard_; }  // readings of beacons off the zone's channel

 private:
  void enter(int zone);
  std::shared_ptr<const RadioHouse> house_;
  core::LocalizerOptions<double> options_;
  std::unique_ptr<firmware_config::HostLocalizer> localizer_;
  std::vector<core::Reading<double>> readings_;
  std::vector<int> plan_index_;
  int zone_ = -1;
  int lost_ = 0;
  std::size_t switches_ = 0, unheard_ = 0;
};

// Replays cycles one at a time, each robot of the log with its own core.
class Replayer {
 public:
  static geometry::Result<std::unique_ptr<Replayer>> make(const geometry::PlanFile& plan, const VerifyOptions& options);
  ~Replayer();
  // One cycle: the rows of one robot and cycle number (at least one).
  void cycle(const LogRow* rows, std::size_t count, FixRecord* out);
  std::size_t zones() const;
  std::size_t zone_switches() const;  // over all robots
  std::size_t unheard() const;        // readings off the channel the robot listened to

 private:
  Replayer() = default;
  struct State;
  std::unique_ptr<State> state_;
};

// Groups a log's rows into cycles as it reads them: memory for one cycle.
class CycleReader {
 public:
  explicit CycleReader(LogReader& reader) : reader_(reader) {}
  // The next cycle's rows into *rows, false at the end or at a bad row (reader's error()).
  bool next(std::vector<LogRow>* rows);

 private:
  LogReader& reader_;
  std::optional<LogRow> ahead_;
  bool started_ = false;
};

// Replays the log robot by robot, cycle by cycle, exactly as the robot would; or says why the
// plan does not fit the robot's header (and the robot could not run it).
geometry::Result<std::vector<FixRecord>> replay(const geometry::PlanFile& plan, const std::vector<LogRow>& log,
                                                const VerifyOptions& options);

// A usable fix further than this from the truth is a gross error: not noise (centimetres at
// the worst) but a wrong solution, such as the mirror root or an echo's, that a robot would act on.
inline constexpr double kGrossError_m = 0.25;

struct ErrorStats {
  std::size_t fixes = 0;
  std::size_t gross = 0;  // fixes more than kGrossError_m off (the worst of them is max)
  double mean = 0.0, p50 = 0.0, p90 = 0.0, p99 = 0.0, max = 0.0;
  double within_1cm = 0.0, within_2cm = 0.0;
  double rmse = 0.0;
  double crlb_rmse = 0.0;  // the Cramér–Rao bound at the true positions, as an RMSE
};

struct Verification {
  std::size_t cycles = 0;
  std::size_t fixes = 0;                        // usable fixes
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
  // A house of radio zones (Robot): their number, how often the robots moved to another zone,
  // and the readings left out because their beacon does not report on the zone's channel the
  // robot listened to then. One zone: 1, 0, 0 (and the JSON and text say nothing of zones).
  std::size_t zones = 1, zone_switches = 0, unheard_readings = 0;
  double into_echoes_share() const {
    return cycles ? static_cast<double>(bursts_into_echoes) / static_cast<double>(cycles) : 0.0;
  }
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

// The error statistics in bounded memory: sums and counts exactly, and for the percentiles a
// histogram of bins 1/4096 of their value wide (the floating-point exponent and the first 12
// bits of the mantissa), each holding its count and its largest value. A percentile is the
// largest value of the bin where the exact nearest rank falls: a value of the data, at most
// 0.025 % above the exact one (5 µm at 2 cm), and exact when its bin holds one value.
class ErrorAccumulator {
 public:
  void add(double error, double crlb_variance);
  ErrorStats stats() const;
  std::size_t count() const { return n_; }
  // Nearest rank (coverage::percentile) as above; NaN when empty.
  double percentile(double p) const;
  double at_rank(std::size_t k) const;  // the k-th smallest (1-based), as above

 private:
  struct Bin {
    std::size_t count = 0;
    double max = 0.0;
  };
  std::map<std::uint32_t, Bin> bins_;
  std::size_t n_ = 0, in1_ = 0, in2_ = 0, gross_ = 0;
  double sum_ = 0.0, sum2_ = 0.0, var_ = 0.0, max_ = 0.0;
};

// evaluate_fixes() one record at a time: memory for the house and the bins, not the records.
class Evaluator {
 public:
  Evaluator(const geometry::PlanFile& plan, const coverage::Scene& scene, const coverage::CoverageGrid& grid,
            bool with_truth);
  // A record compared with the truth at its time (NaN without one).
  struct Compared {
    double error = std::numeric_limits<double>::quiet_NaN();
    double truth_x = std::numeric_limits<double>::quiet_NaN();
    double truth_y = std::numeric_limits<double>::quiet_NaN();
    int localizable = 0;
  };
  Compared add(const FixRecord& fix, const PathPoint* truth);
  Verification finish();  // without the per-record vectors

 private:
  const geometry::PlanFile& plan_;
  const coverage::Scene& scene_;
  const coverage::CoverageGrid& grid_;
  bool with_truth_;
  double sigma_, ze_;
  Verification v_;
  std::map<std::string, double> last_t_;
  ErrorAccumulator spacing_ms_, all_, localizable_, settled_;
  std::vector<ErrorAccumulator> rooms_;
};

// positions.csv: its header, and one record's row appended to *out.
extern const char* const kPositionsHeader;
void append_position_row(const FixRecord& fix, const Evaluator::Compared& c, std::string* out);

// Statistics against a truth path (interpolated at each fix's time). The coverage grid is the
// plan's own (all beacons, final cell), which says where the plan calls a point localizable.
Verification evaluate_fixes(const geometry::PlanFile& plan, const coverage::Scene& scene,
                            const coverage::CoverageGrid& grid, const std::vector<FixRecord>& fixes,
                            const std::vector<PathPoint>* truth);

// The cell of the coverage grid that says where the plan localizes a true position (verify_stream).
inline constexpr double kTruthGridCell_m = 0.02;

// What verify_stream() reads: a log and, when given, the truth of the one robot in it.
struct VerifyInputs {
  std::string log;    // LOG.csv, read as LogReader reads it
  std::string truth;  // PATH.csv (PathReader::Kind::truth); empty: no truth
};

// Each cycle's fix as verify_stream() makes it, with its comparison with the truth (NaN
// without one), handed on at once and not kept (sappo verify writes positions.csv from them).
struct FixSink {
  virtual ~FixSink() = default;
  virtual void fix(const FixRecord& fix, const Evaluator::Compared& compared) = 0;
};

struct StreamedVerification {
  Verification verification;  // Evaluator::finish(), with the replay's zones
  // With a truth: the plan's coverage (its grid of kTruthGridCell_m) that said where a true
  // position is localizable, for the pictures.
  std::optional<coverage::ExactCoverage> exact;
  std::optional<coverage::CoverageGrid> grid;
  std::size_t readings = 0;
  std::size_t outside_truth = 0;  // readings before the truth's first time or after its last
  double log_first_t_s = 0.0, log_last_t_s = 0.0;
  double truth_first_t_s = 0.0, truth_last_t_s = 0.0;  // with a truth and a reading
};

// The log read and replayed cycle by cycle as the robot would (Replayer), each fix compared
// with the truth at its time (TruthCursor) and handed to `sink`: memory follows the house and
// the robots, not the log. With a truth the log must be one robot's, and every row of the
// truth is checked, also past the log's last time. Or the first bad row of either file, or
// why the plan does not fit the robot's header.
geometry::Result<StreamedVerification> verify_stream(const geometry::PlanFile& plan, const coverage::Scene& scene,
                                                     const VerifyInputs& inputs, const VerifyOptions& options,
                                                     FixSink& sink);
// When the truth covers only part of the log (not an error: a truth may be cut to a stretch
// on purpose, but worth saying), the warning that says so: the readings outside it were
// compared with its first or last point. Empty when it covers the whole log.
std::string truth_span_warning(const StreamedVerification& s, const VerifyInputs& inputs);

std::string status_name(core::FixStatus status);
std::string positions_csv(const std::vector<FixRecord>& fixes, const Verification& v);
// docs/spec.md §11 JSON (stable key order) and a readable summary.
std::string verification_json(const Verification& v);
std::string verification_text(const Verification& v, const std::string& filter);
// The line verification_text() adds when v.echo_overlap(), for a caller that prints JSON.
std::string echo_overlap_warning(const Verification& v);

}  // namespace sappo::verification
