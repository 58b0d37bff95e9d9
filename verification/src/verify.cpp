#include "sappo/verification/verify.hpp"
#include "sappo/geometry/limits.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "sappo/firmware_config/deployment.hpp"
#include "sappo/geometry/text.hpp"

namespace sappo::verification {

// The plan as the robot's core has it: the firmware headers' own conversion.
using firmware_config::build_deployment;
using firmware_config::HostDeployment;
using firmware_config::HostFix;
using firmware_config::HostLimits;
using firmware_config::HostLocalizer;
using firmware_config::localizer_options;
using firmware_config::motion_late_share_in_range;
using firmware_config::motion_max_sigma_in_range;
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double rounded(double v, double unit) {
  const double scale = std::round(1.0 / unit);
  return std::round(v * scale) / scale;
}

nlohmann::ordered_json stats_json(const ErrorStats& s) {
  nlohmann::ordered_json j;
  j["fixes"] = s.fixes;
  j["gross_errors"] = s.gross;
  if (s.fixes == 0) {
    // No fixes, no figures: null rather than a misleading zero error.
    for (const char* key : {"error_m", "within_1cm", "within_2cm", "rmse_m", "crlb_rmse_m"}) j[key] = nullptr;
    return j;
  }
  j["error_m"] = {{"mean", rounded(s.mean, 1e-6)},
                  {"p50", rounded(s.p50, 1e-6)},
                  {"p90", rounded(s.p90, 1e-6)},
                  {"p99", rounded(s.p99, 1e-6)},
                  {"max", rounded(s.max, 1e-6)}};
  j["within_1cm"] = rounded(s.within_1cm, 1e-6);
  j["within_2cm"] = rounded(s.within_2cm, 1e-6);
  j["rmse_m"] = rounded(s.rmse, 1e-6);
  j["crlb_rmse_m"] = rounded(s.crlb_rmse, 1e-6);
  return j;
}

std::string mm(double m) { return geometry::fixed(m * 1000.0, 1); }
std::string pct(double f) { return geometry::percent(f, 1); }

}  // namespace

std::string status_name(core::FixStatus s) {
  switch (s) {
    case core::FixStatus::kOk:
      return "ok";
    case core::FixStatus::kNotConverged:
      return "not_converged";
    case core::FixStatus::kAmbiguous:
      return "ambiguous";
    case core::FixStatus::kTooFewReadings:
      return "too_few_readings";
    case core::FixStatus::kNoIntersection:
      return "no_intersection";
    case core::FixStatus::kNoFeasibleRoot:
      return "no_feasible_root";
    case core::FixStatus::kSingular:
      return "singular";
    case core::FixStatus::kInvalidSetup:
      return "invalid_setup";
    case core::FixStatus::kPoorGeometry:
      return "poor_geometry";
    case core::FixStatus::kContradicted:
      return "contradicted";
    case core::FixStatus::kTentative:
      return "tentative";
    case core::FixStatus::kUncertain:
      return "uncertain";
  }
  return "unknown";
}

bool VerifyOptions::IsValid(geometry::FieldError* error) const {
  auto fail = [&](const std::string& field, const std::string& rule) {
    if (error) *error = {field, rule};
    return false;
  };
  // 0 would gate every reading of a robot that moves at all: a top speed is above 0.
  if (zone_max_beacons < 2 || zone_max_beacons > firmware_config::kMaxBeacons) {
    return fail("zone_max_beacons", "must be 2.." + std::to_string(firmware_config::kMaxBeacons) + ", got " +
                                        std::to_string(zone_max_beacons));
  }
  if (!(max_speed_mps > 0.0 && max_speed_mps <= 20.0))
    return fail("max_speed_mps", "must be in (0, 20] m/s, got " + geometry::general(max_speed_mps));
  if (window < 1 || window > HostLimits::kMaxWindow)
    return fail("window", "must be in 1..16, got " + std::to_string(window));
  if (!(ema_alpha > 0.0 && ema_alpha <= 1.0))
    return fail("ema_alpha", "must be in (0, 1], got " + geometry::general(ema_alpha));
  if (!(kalman_q_m2 >= 0.0 && kalman_q_m2 <= 1.0))
    return fail("kalman_q_m2", "must be in [0, 1] m², got " + geometry::general(kalman_q_m2));
  if (!(track_alpha > 0.0 && track_alpha <= 1.0))
    return fail("track_alpha", "must be in (0, 1], got " + geometry::general(track_alpha));
  if (!(track_beta >= 0.0 && track_beta <= 1.0))
    return fail("track_beta", "must be in [0, 1], got " + geometry::general(track_beta));
  if (!(motion_accel_psd > 0.0 && motion_accel_psd <= 100.0))
    return fail("motion_accel_psd", "must be in (0, 100] m²/s³, got " + geometry::general(motion_accel_psd));
  if (!motion_max_sigma_in_range(motion_max_sigma_m))
    return fail("motion_max_sigma_m", "must be in [0, 1] m, got " + geometry::general(motion_max_sigma_m));
  if (!motion_late_share_in_range(motion_late_share))
    return fail("motion_late_share", "must be in [0, 0.5], got " + geometry::general(motion_late_share));
  return true;
}

namespace {

// Whether the plan localizes p, in cell: the grid's verdict of the cell's centre, except near
// the edge of the localizable area (a neighbouring cell differs), where a point a centimetre
// from the centre may lie on the other side: there, SPEC §3 decides at p itself.
bool plan_localizes(const geometry::PlanFile& plan, const coverage::Scene& scene, const coverage::CoverageGrid& grid,
                    geometry::Vec2 p, std::size_t cell) {
  auto at = [&](std::size_t c) {
    const auto sample = grid.at(c);
    return sample.localizable && sample.navigable;
  };
  const bool here = at(cell);
  const int nx = grid.grid.nx, ny = grid.grid.ny;
  const int i = static_cast<int>(cell % static_cast<std::size_t>(nx)),
            j = static_cast<int>(cell / static_cast<std::size_t>(nx));
  for (int dj = -1; dj <= 1; ++dj) {
    for (int di = -1; di <= 1; ++di) {
      const int a = i + di, b = j + dj;
      if (a < 0 || b < 0 || a >= nx || b >= ny || at(grid.grid.index(a, b)) == here) continue;
      return coverage::coverage_at(scene, plan.beacons, p).localizable;
    }
  }
  return here;
}

}  // namespace

// ---- ErrorAccumulator

namespace {
// The bin of a value >= 0: its exponent and the first kMantissaBits of its mantissa, in order.
constexpr int kMantissaBits = 12;
std::uint32_t bin_of(double v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  return static_cast<std::uint32_t>(bits >> (52 - kMantissaBits));
}
}  // namespace

void ErrorAccumulator::add(double error, double crlb_variance) {
  ++n_;
  sum_ += error;
  sum2_ += error * error;
  var_ += crlb_variance;
  in1_ += error <= 0.01;
  in2_ += error <= 0.02;
  gross_ += error > kGrossError_m;
  max_ = n_ == 1 ? error : std::max(max_, error);
  Bin& b = bins_[bin_of(std::max(error, 0.0))];
  b.max = b.count == 0 ? error : std::max(b.max, error);
  ++b.count;
}

double ErrorAccumulator::percentile(double p) const {
  if (n_ == 0) return kNaN;
  // coverage::percentile's nearest rank.
  const double rank = std::ceil(p / 100.0 * static_cast<double>(n_));
  return at_rank(static_cast<std::size_t>(std::clamp(rank, 1.0, static_cast<double>(n_))));
}

double ErrorAccumulator::at_rank(std::size_t k) const {
  if (n_ == 0) return kNaN;
  std::size_t seen = 0;
  for (const auto& [key, bin] : bins_) {
    seen += bin.count;
    if (seen >= k) return bin.max;
  }
  return max_;
}

ErrorStats ErrorAccumulator::stats() const {
  ErrorStats s;
  s.fixes = n_;
  s.gross = gross_;
  if (n_ == 0) return s;
  const double n = static_cast<double>(n_);
  s.mean = sum_ / n;
  s.rmse = std::sqrt(sum2_ / n);
  s.crlb_rmse = std::sqrt(var_ / n);
  s.within_1cm = static_cast<double>(in1_) / n;
  s.within_2cm = static_cast<double>(in2_) / n;
  s.max = max_;
  s.p50 = percentile(50.0);
  s.p90 = percentile(90.0);
  s.p99 = percentile(99.0);
  return s;
}

// ---- Evaluator

Evaluator::Evaluator(const geometry::PlanFile& plan, const coverage::Scene& scene, const coverage::CoverageGrid& grid,
                     bool with_truth)
    : plan_(plan),
      scene_(scene),
      grid_(grid),
      with_truth_(with_truth),
      sigma_(localizer_options(plan).sigma_range_m),
      ze_(plan.floorplan.system.emitter_height_m),
      rooms_(scene.room_count()) {
  v_.min_cycle_ms = plan.floorplan.system.min_cycle_ms;
}

Evaluator::Compared Evaluator::add(const FixRecord& f, const PathPoint* truth) {
  ++v_.cycles;
  ++v_.statuses[status_name(f.status)];
  v_.fixes += f.usable();
  v_.bursts_into_echoes += f.into_echoes;
  const auto last = last_t_.find(f.robot);
  if (last != last_t_.end()) {
    spacing_ms_.add((f.t_s - last->second) * 1e3, 0.0);
    last->second = f.t_s;
  } else {
    last_t_.emplace(f.robot, f.t_s);
  }
  Compared c;
  if (!with_truth_ || !truth) return c;
  const PathPoint& at = *truth;
  c.truth_x = at.x;
  c.truth_y = at.y;
  const auto truth_cell = grid_.grid.cell_of({at.x, at.y});
  c.localizable = truth_cell && plan_localizes(plan_, scene_, grid_, {at.x, at.y}, *truth_cell);
  if (!f.usable()) return c;
  c.error = std::hypot(f.x - at.x, f.y - at.y);
  // Cramér–Rao at the true position for the beacons this fix used: (σ·HDOP)², SPEC §3.
  const double hdop =
      coverage::hdop_at({at.x, at.y}, plan_.beacons, f.beacons.data(), static_cast<int>(f.beacons.size()), ze_);
  const double var = std::isfinite(hdop) ? sigma_ * sigma_ * hdop * hdop : 0.0;
  all_.add(c.error, var);
  if (c.localizable) localizable_.add(c.error, var);
  if (c.localizable && f.settled) settled_.add(c.error, var);
  const int truth_room = truth_cell ? grid_.at(*truth_cell).room : -1;
  if (truth_room >= 0) rooms_[static_cast<std::size_t>(truth_room)].add(c.error, var);
  return c;
}

Verification Evaluator::finish() {
  Verification v = v_;
  // The median spacing: the percentile's bin maximum, within 0.025 % (under 8 µs at 30 ms).
  // (The upper median, as std::nth_element at n / 2 gave it.)
  if (spacing_ms_.count() > 0) v.median_cycle_ms = spacing_ms_.at_rank(spacing_ms_.count() / 2 + 1);
  if (!with_truth_) return v;
  v.all = all_.stats();
  v.localizable = localizable_.stats();
  v.settled = settled_.stats();
  for (std::size_t r = 0; r < rooms_.size(); ++r) v.rooms.push_back({plan_.floorplan.rooms[r].id, rooms_[r].stats()});
  return v;
}

Verification evaluate_fixes(const geometry::PlanFile& plan, const coverage::Scene& scene,
                            const coverage::CoverageGrid& grid, const std::vector<FixRecord>& fixes,
                            const std::vector<PathPoint>* truth) {
  const bool with_truth = truth && !truth->empty();
  Evaluator e(plan, scene, grid, with_truth);
  std::vector<double> errors(fixes.size(), kNaN), truth_x(fixes.size(), kNaN), truth_y(fixes.size(), kNaN);
  std::vector<int> truth_localizable(fixes.size(), 0);
  for (std::size_t i = 0; i < fixes.size(); ++i) {
    PathPoint at;
    if (with_truth) at = path_at(*truth, fixes[i].t_s);
    const auto c = e.add(fixes[i], with_truth ? &at : nullptr);
    errors[i] = c.error;
    truth_x[i] = c.truth_x;
    truth_y[i] = c.truth_y;
    truth_localizable[i] = c.localizable;
  }
  Verification v = e.finish();
  v.errors = std::move(errors);
  v.truth_x = std::move(truth_x);
  v.truth_y = std::move(truth_y);
  v.truth_localizable = std::move(truth_localizable);
  return v;
}

const char* const kPositionsHeader =
    "robot,cycle,t_s,status,x,y,hdop,used,room,truth_x,truth_y,error_m,plan_localizable,settled";

void append_position_row(const FixRecord& f, const Evaluator::Compared& c, std::string* out) {
  char buf[256];
  const bool has_position = f.usable() || f.status == core::FixStatus::kAmbiguous;
  *out += f.robot;
  std::snprintf(buf, sizeof buf, ",%lld,%.6f,%s,", f.cycle, f.t_s, status_name(f.status).c_str());
  *out += buf;
  if (has_position) {
    std::snprintf(buf, sizeof buf, "%.6f,%.6f,%.4f,", f.x, f.y, f.hdop);
    *out += buf;
  } else {
    *out += ",,,";
  }
  std::snprintf(buf, sizeof buf, "%d,%d,", f.used, f.room);
  *out += buf;
  if (std::isfinite(c.truth_x)) {
    std::snprintf(buf, sizeof buf, "%.6f,%.6f,", c.truth_x, c.truth_y);
    *out += buf;
    if (std::isfinite(c.error)) {
      std::snprintf(buf, sizeof buf, "%.6f", c.error);
      *out += buf;
    }
    *out += ',' + std::to_string(c.localizable) + ',';
  } else {
    *out += ",,,,";
  }
  *out += f.usable() ? (f.settled ? "1" : "0") : "";
  *out += '\n';
}

std::string positions_csv(const std::vector<FixRecord>& fixes, const Verification& v) {
  std::string out = std::string(kPositionsHeader) + "\n";
  for (std::size_t i = 0; i < fixes.size(); ++i) {
    Evaluator::Compared c;
    if (i < v.truth_x.size()) c = {v.errors[i], v.truth_x[i], v.truth_y[i], v.truth_localizable[i]};
    append_position_row(fixes[i], c, &out);
  }
  return out;
}

std::string echo_overlap_warning(const Verification& v) {
  char buf[768];
  std::snprintf(buf, sizeof buf,
                "Warning: %.1f %% of the bursts (%zu of %zu, %.1f ms apart at the median, against %g ms "
                "min_cycle_ms) came while a wall bounce of the burst before could still reach a beacon "
                "ahead of the direct path (the plan's walls, seen from the core's fixes). A beacon then may "
                "time that echo (seed §11.1.2): the core leaves out those it can tell, but fixes may be "
                "metres off. The quiet cycle (sappo simulate --cycle quiet; Localizer::quiet_delay_s on the "
                "robot) holds each burst until the echoes have passed.",
                100.0 * v.into_echoes_share(), v.bursts_into_echoes, v.cycles, v.median_cycle_ms.value_or(0.0),
                v.min_cycle_ms);
  return buf;
}

std::string verification_json(const Verification& v) {
  nlohmann::ordered_json j;
  j["fixes"] = v.fixes;
  j["cycles"] = v.cycles;
  if (v.all) {
    const auto s = stats_json(*v.all);
    j["error_m"] = s["error_m"];
    j["within_1cm"] = s["within_1cm"];
    j["within_2cm"] = s["within_2cm"];
    j["rmse_m"] = s["rmse_m"];
    j["crlb_rmse_m"] = s["crlb_rmse_m"];
    // The fixes more than gross_error_m.over off, and the worst of them (null: none).
    j["gross_errors"] = v.all->gross;
    j["gross_error_m"] = {
        {"over", kGrossError_m},
        {"worst", v.all->gross ? nlohmann::ordered_json(rounded(v.all->max, 1e-6)) : nlohmann::ordered_json()}};
    j["localizable"] = stats_json(*v.localizable);
    j["settled"] = stats_json(*v.settled);
    j["rooms"] = nlohmann::ordered_json::array();
    for (const auto& r : v.rooms) {
      nlohmann::ordered_json entry;
      entry["id"] = r.id;
      const auto stats = stats_json(r.stats);
      for (const auto& [key, value] : stats.items()) entry[key] = value;
      j["rooms"].push_back(std::move(entry));
    }
  }
  nlohmann::ordered_json statuses;
  for (const auto& [name, n] : v.statuses) statuses[name] = n;
  j["statuses"] = statuses;
  j["median_cycle_ms"] =
      v.median_cycle_ms ? nlohmann::ordered_json(std::round(*v.median_cycle_ms * 1e3) / 1e3) : nlohmann::ordered_json();
  j["min_cycle_ms"] = v.min_cycle_ms;
  j["bursts_into_echoes"] = std::round(v.into_echoes_share() * 1e6) / 1e6;
  j["echo_overlap"] = v.echo_overlap();
  if (v.zones > 1) {
    j["radio_zones"] = {{"zones", v.zones}, {"switches", v.zone_switches}, {"unheard_readings", v.unheard_readings}};
  }
  return j.dump(2) + "\n";
}

std::string verification_text(const Verification& v, const std::string& filter) {
  std::ostringstream os;
  os << "Replayed " << v.cycles << " cycles through the localization core (filter: " << filter << "): " << v.fixes
     << " usable fixes.\n";
  os << "Cycle outcomes:";
  for (const auto& [name, n] : v.statuses) os << " " << name << " " << n << ";";
  if (v.echo_overlap()) os << "\n" << echo_overlap_warning(v);
  os << "\n";
  if (v.zones > 1) {
    os << "Radio zones: " << v.zones << "; the robot moved to another zone " << v.zone_switches << " times; "
       << v.unheard_readings << " readings were left out, their beacons not on the channel it listened to.\n";
  }
  if (!v.all) {
    os << "No truth given (--truth PATH.csv): no errors to report.\n";
    return os.str();
  }
  auto row = [&](const char* label, const ErrorStats& s) {
    char buf[256];
    if (s.fixes == 0) {
      std::snprintf(buf, sizeof buf, "  %-28s %7zu  (no usable fix)\n", label, s.fixes);
      os << buf;
      return;
    }
    std::snprintf(buf, sizeof buf, "  %-28s %7zu  %6s %6s %6s %6s %7s  %8s %8s  %6s / %s\n", label, s.fixes,
                  mm(s.p50).c_str(), mm(s.p90).c_str(), mm(s.p99).c_str(), mm(s.max).c_str(), mm(s.mean).c_str(),
                  pct(s.within_1cm).c_str(), pct(s.within_2cm).c_str(), mm(s.rmse).c_str(), mm(s.crlb_rmse).c_str());
    os << buf;  // the last column unpadded: no trailing blanks
  };
  os << "\nError against the truth (mm)   fixes     p50    p90    p99    max    mean   ≤ 1 cm   ≤ 2 cm    RMSE / "
        "CRLB\n";
  row("all fixes", *v.all);
  row("where the plan localizes", *v.localizable);
  row("  of those, settled", *v.settled);
  for (const auto& r : v.rooms) row(("room " + geometry::printable(r.id)).c_str(), r.stats);
  os << "\nGross errors (usable fixes more than " << geometry::fixed(kGrossError_m, 2) << " m off): " << v.all->gross;
  if (v.all->gross) {
    os << ", the worst " << geometry::fixed(v.all->max, 2) << " m; " << v.localizable->gross
       << " of them where the plan localizes";
  }
  os << ".\n";
  os << "CRLB: the Cramér–Rao bound at the true positions for the beacons each fix used, as an RMSE.\n";
  if (filter == "motion") {
    core::LocalizerOptions<double> motion;
    motion.filter = core::RangeFilter::kMotion;
    os << "Settled: the motion filter had taken " << motion.settle_length(HostLimits::kMaxWindow)
       << " fixes since it (re)started.\n";
  } else {
    os << "Settled: every reading's range filter had warmed up (its length in readings since it started).\n";
  }
  return os.str();
}

}  // namespace sappo::verification
