#include "sappo/verification/verify.hpp"
#include "sappo/geometry/limits.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "sappo/firmware_config/deployment.hpp"
#include "sappo/geometry/text.hpp"

namespace sappo::verification {

// The plan as the robot's core has it: the firmware headers' own conversion.
using firmware_config::HostDeployment;
using firmware_config::HostFix;
using firmware_config::HostLimits;
using firmware_config::HostLocalizer;
using firmware_config::build_deployment;
using firmware_config::localizer_options;
using firmware_config::motion_late_share_in_range;
using firmware_config::motion_max_sigma_in_range;
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Sample {
  double error;
  double crlb_variance;
};

ErrorStats stats_of(std::vector<Sample> samples) {
  ErrorStats s;
  s.fixes = samples.size();
  if (samples.empty()) return s;
  std::vector<double> e;
  double sum = 0, sum2 = 0, var = 0;
  std::size_t in1 = 0, in2 = 0;
  for (const auto& x : samples) {
    e.push_back(x.error);
    sum += x.error;
    sum2 += x.error * x.error;
    var += x.crlb_variance;
    in1 += x.error <= 0.01;
    in2 += x.error <= 0.02;
  }
  const double n = static_cast<double>(samples.size());
  s.mean = sum / n;
  s.rmse = std::sqrt(sum2 / n);
  s.crlb_rmse = std::sqrt(var / n);
  s.within_1cm = static_cast<double>(in1) / n;
  s.within_2cm = static_cast<double>(in2) / n;
  s.max = *std::max_element(e.begin(), e.end());
  s.p50 = coverage::percentile(e, 50.0);
  s.p90 = coverage::percentile(e, 90.0);
  s.p99 = coverage::percentile(e, 99.0);
  return s;
}

double rounded(double v, double unit) {
  const double scale = std::round(1.0 / unit);
  return std::round(v * scale) / scale;
}

nlohmann::ordered_json stats_json(const ErrorStats& s) {
  nlohmann::ordered_json j;
  j["fixes"] = s.fixes;
  if (s.fixes == 0) {
    // No fixes, no figures: null rather than a misleading zero error.
    for (const char* key : {"error_m", "within_1cm", "within_2cm", "rmse_m", "crlb_rmse_m"}) j[key] = nullptr;
    return j;
  }
  j["error_m"] = {{"mean", rounded(s.mean, 1e-6)}, {"p50", rounded(s.p50, 1e-6)},
                  {"p90", rounded(s.p90, 1e-6)},   {"p99", rounded(s.p99, 1e-6)},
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
    case core::FixStatus::kOk: return "ok";
    case core::FixStatus::kNotConverged: return "not_converged";
    case core::FixStatus::kAmbiguous: return "ambiguous";
    case core::FixStatus::kTooFewReadings: return "too_few_readings";
    case core::FixStatus::kNoIntersection: return "no_intersection";
    case core::FixStatus::kNoFeasibleRoot: return "no_feasible_root";
    case core::FixStatus::kSingular: return "singular";
    case core::FixStatus::kInvalidSetup: return "invalid_setup";
    case core::FixStatus::kPoorGeometry: return "poor_geometry";
    case core::FixStatus::kContradicted: return "contradicted";
    case core::FixStatus::kTentative: return "tentative";
    case core::FixStatus::kUncertain: return "uncertain";
  }
  return "unknown";
}

bool VerifyOptions::IsValid(geometry::FieldError* error) const {
  auto fail = [&](const std::string& field, const std::string& rule) {
    if (error) *error = {field, rule};
    return false;
  };
  // 0 would gate every reading of a robot that moves at all: a top speed is above 0.
  if (!(max_speed_mps > 0.0 && max_speed_mps <= 20.0)) return fail("max_speed_mps", "must be in (0, 20] m/s, got " + geometry::general(max_speed_mps));
  if (window < 1 || window > HostLimits::kMaxWindow) return fail("window", "must be in 1..16, got " + std::to_string(window));
  if (!(ema_alpha > 0.0 && ema_alpha <= 1.0)) return fail("ema_alpha", "must be in (0, 1], got " + geometry::general(ema_alpha));
  if (!(kalman_q_m2 >= 0.0 && kalman_q_m2 <= 1.0)) return fail("kalman_q_m2", "must be in [0, 1] m², got " + geometry::general(kalman_q_m2));
  if (!(track_alpha > 0.0 && track_alpha <= 1.0)) return fail("track_alpha", "must be in (0, 1], got " + geometry::general(track_alpha));
  if (!(track_beta >= 0.0 && track_beta <= 1.0)) return fail("track_beta", "must be in [0, 1], got " + geometry::general(track_beta));
  if (!(motion_accel_psd > 0.0 && motion_accel_psd <= 100.0)) return fail("motion_accel_psd", "must be in (0, 100] m²/s³, got " + geometry::general(motion_accel_psd));
  if (!motion_max_sigma_in_range(motion_max_sigma_m)) return fail("motion_max_sigma_m", "must be in [0, 1] m, got " + geometry::general(motion_max_sigma_m));
  if (!motion_late_share_in_range(motion_late_share)) return fail("motion_late_share", "must be in [0, 0.5], got " + geometry::general(motion_late_share));
  return true;
}

namespace {
// How much later than a quiet robot's own verdict a burst must still be inside a bounce's
// span to count as sent into it (verify's fixes may differ from the robot's by centimetres).
constexpr double kQuietSlack_s = 3e-4;
}  // namespace

geometry::Result<std::vector<FixRecord>> replay(const geometry::PlanFile& plan, const std::vector<LogRow>& log,
                                                const VerifyOptions& options) {
  auto deployment = std::make_unique<HostDeployment>();
  if (auto error = build_deployment(plan, deployment.get())) return geometry::Result<std::vector<FixRecord>>::failure(*error);
  auto localizer_opts = localizer_options(plan);
  localizer_opts.filter = options.filter;
  localizer_opts.max_speed_mps = options.max_speed_mps;
  localizer_opts.window = options.window;
  localizer_opts.ema_alpha = options.ema_alpha;
  localizer_opts.kalman_q_m2 = options.kalman_q_m2;
  localizer_opts.track_alpha = options.track_alpha;
  localizer_opts.track_beta = options.track_beta;
  localizer_opts.motion_accel_psd = options.motion_accel_psd;
  localizer_opts.set_motion_max_sigma(options.motion_max_sigma_m);
  localizer_opts.motion_late_share = options.motion_late_share;
  struct RobotState {
    std::unique_ptr<HostLocalizer> localizer;
    std::unique_ptr<HostFix> fix;
    std::optional<double> last_t_s;  // its previous cycle's burst
  };
  const double min_cycle_s = plan.floorplan.system.min_cycle_ms * 1e-3;
  const double room_temperature_c = plan.floorplan.system.temperature_c;
  std::map<std::string, RobotState> robots;
  std::vector<FixRecord> out;
  std::vector<core::Reading<double>> readings;
  std::vector<int> indices;
  for (std::size_t i = 0; i < log.size();) {
    // One cycle: the consecutive rows of one robot and cycle number.
    std::size_t j = i;
    readings.clear();
    indices.clear();
    while (j < log.size() && log[j].cycle == log[i].cycle && log[j].robot == log[i].robot) {
      readings.push_back({log[j].beacon, log[j].tof_us, log[j].temperature_c});
      indices.push_back(log[j].beacon);
      ++j;
    }
    auto& state = robots[log[i].robot];
    if (!state.localizer) {
      state.localizer = std::make_unique<HostLocalizer>(*deployment, localizer_opts);
      state.fix = std::make_unique<HostFix>();
    }
    HostFix& fix = *state.fix;
    // Before this cycle, as the robot would have decided when to burst: whether a wall bounce
    // of the previous burst could still beat a beacon's direct path (the quiet cycle's rule).
    // (10 µs of slack: a log's times are written to the microsecond.) A quiet robot bursts
    // right at the end of such a span; a replay whose fixes differ from the robot's (another
    // filter, lagging a moving robot by centimetres) puts the end a little later, so a burst
    // counts only if 300 µs (10 cm of flight) later it would still have been inside one.
    bool into_echoes = false;
    if (state.last_t_s && log[i].t_s - *state.last_t_s < min_cycle_s - 1e-5) {
      const double spacing = log[i].t_s - *state.last_t_s;
      const double temperature = readings.empty() ? room_temperature_c : readings.front().temperature_c;
      auto inside = [&](double at) { return state.localizer->quiet_delay_s(at, min_cycle_s, temperature) > at + 1e-6; };
      into_echoes = inside(spacing) && inside(spacing + kQuietSlack_s);
    }
    state.last_t_s = log[i].t_s;
    state.localizer->update(core::Cycle<double>{log[i].t_s, readings.data(), static_cast<int>(readings.size())}, &fix);
    FixRecord r;
    r.into_echoes = into_echoes;
    r.robot = log[i].robot;
    r.cycle = log[i].cycle;
    r.t_s = log[i].t_s;
    r.status = fix.status;
    r.x = fix.position.x;
    r.y = fix.position.y;
    r.hdop = fix.hdop;
    r.used = fix.used;
    r.settled = fix.settled;
    r.room = fix.room;
    for (int k = 0; k < fix.reading_count; ++k) {
      if (fix.reading_status[k] == core::ReadingStatus::kUsed) r.beacons.push_back(indices[static_cast<std::size_t>(k)]);
    }
    out.push_back(std::move(r));
    i = j;
  }
  // Keep the deployment alive as long as the localizers: they point into it.
  robots.clear();
  return geometry::Result<std::vector<FixRecord>>::success(std::move(out));
}

namespace {

// Whether the plan localizes p, in cell: the grid's verdict of the cell's centre, except near
// the edge of the localizable area (a neighbouring cell differs), where a point a centimetre
// from the centre may lie on the other side: there, SPEC §3 decides at p itself.
bool plan_localizes(const geometry::PlanFile& plan, const coverage::Scene& scene,
                    const coverage::CoverageGrid& grid, geometry::Vec2 p, std::size_t cell) {
  auto at = [&](std::size_t c) {
    const auto sample = grid.at(c);
    return sample.localizable && sample.navigable;
  };
  const bool here = at(cell);
  const int nx = grid.grid.nx, ny = grid.grid.ny;
  const int i = static_cast<int>(cell % static_cast<std::size_t>(nx)), j = static_cast<int>(cell / static_cast<std::size_t>(nx));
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

Verification evaluate_fixes(const geometry::PlanFile& plan, const coverage::Scene& scene,
                            const coverage::CoverageGrid& grid, const std::vector<FixRecord>& fixes,
                            const std::vector<PathPoint>* truth) {
  Verification v;
  v.cycles = fixes.size();
  v.errors.assign(fixes.size(), kNaN);
  v.truth_x.assign(fixes.size(), kNaN);
  v.truth_y.assign(fixes.size(), kNaN);
  v.truth_localizable.assign(fixes.size(), 0);
  std::map<std::string, double> last_t;
  std::vector<double> spacing_ms;
  for (const auto& f : fixes) {
    ++v.statuses[status_name(f.status)];
    v.fixes += f.usable();
    v.bursts_into_echoes += f.into_echoes;
    const auto last = last_t.find(f.robot);
    if (last != last_t.end()) spacing_ms.push_back((f.t_s - last->second) * 1e3);
    last_t[f.robot] = f.t_s;
  }
  v.min_cycle_ms = plan.floorplan.system.min_cycle_ms;
  if (!spacing_ms.empty()) {
    auto mid = spacing_ms.begin() + static_cast<std::ptrdiff_t>(spacing_ms.size() / 2);
    std::nth_element(spacing_ms.begin(), mid, spacing_ms.end());
    v.median_cycle_ms = *mid;
  }
  if (!truth || truth->empty()) return v;
  const double sigma = localizer_options(plan).sigma_range_m;
  const double ze = plan.floorplan.system.emitter_height_m;
  std::vector<Sample> all, localizable, settled;
  std::vector<std::vector<Sample>> per_room(scene.room_count());
  for (std::size_t i = 0; i < fixes.size(); ++i) {
    const FixRecord& f = fixes[i];
    const PathPoint at = path_at(*truth, f.t_s);
    v.truth_x[i] = at.x;
    v.truth_y[i] = at.y;
    const auto truth_cell = grid.grid.cell_of({at.x, at.y});
    v.truth_localizable[i] = truth_cell && plan_localizes(plan, scene, grid, {at.x, at.y}, *truth_cell);
    if (!f.usable()) continue;
    const double error = std::hypot(f.x - at.x, f.y - at.y);
    v.errors[i] = error;
    // Cramér–Rao at the true position for the beacons this fix used: (σ·HDOP)², SPEC §3.
    const double hdop = coverage::hdop_at({at.x, at.y}, plan.beacons, f.beacons.data(),
                                          static_cast<int>(f.beacons.size()), ze);
    const Sample sample{error, std::isfinite(hdop) ? sigma * sigma * hdop * hdop : 0.0};
    all.push_back(sample);
    if (v.truth_localizable[i]) localizable.push_back(sample);
    if (v.truth_localizable[i] && f.settled) settled.push_back(sample);
    const int truth_room = truth_cell ? grid.at(*truth_cell).room : -1;
    if (truth_room >= 0) per_room[static_cast<std::size_t>(truth_room)].push_back(sample);
  }
  v.all = stats_of(all);
  v.localizable = stats_of(localizable);
  v.settled = stats_of(settled);
  for (std::size_t r = 0; r < per_room.size(); ++r) {
    v.rooms.push_back({plan.floorplan.rooms[r].id, stats_of(per_room[r])});
  }
  return v;
}

std::string positions_csv(const std::vector<FixRecord>& fixes, const Verification& v) {
  std::string out = "robot,cycle,t_s,status,x,y,hdop,used,room,truth_x,truth_y,error_m,plan_localizable,settled\n";
  char buf[256];
  for (std::size_t i = 0; i < fixes.size(); ++i) {
    const auto& f = fixes[i];
    const bool has_position = f.usable() || f.status == core::FixStatus::kAmbiguous;
    out += f.robot + ',' + std::to_string(f.cycle) + ',';
    std::snprintf(buf, sizeof buf, "%.6f,%s,", f.t_s, status_name(f.status).c_str());
    out += buf;
    if (has_position) {
      std::snprintf(buf, sizeof buf, "%.6f,%.6f,%.4f,", f.x, f.y, f.hdop);
      out += buf;
    } else {
      out += ",,,";
    }
    out += std::to_string(f.used) + ',' + std::to_string(f.room) + ',';
    if (i < v.truth_x.size() && std::isfinite(v.truth_x[i])) {
      std::snprintf(buf, sizeof buf, "%.6f,%.6f,", v.truth_x[i], v.truth_y[i]);
      out += buf;
      if (std::isfinite(v.errors[i])) {
        std::snprintf(buf, sizeof buf, "%.6f", v.errors[i]);
        out += buf;
      }
      out += ',' + std::to_string(v.truth_localizable[i]) + ',';
    } else {
      out += ",,,,";
    }
    out += f.usable() ? (f.settled ? "1" : "0") : "";
    out += '\n';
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
  j["median_cycle_ms"] = v.median_cycle_ms ? nlohmann::ordered_json(std::round(*v.median_cycle_ms * 1e3) / 1e3)
                                           : nlohmann::ordered_json();
  j["min_cycle_ms"] = v.min_cycle_ms;
  j["bursts_into_echoes"] = std::round(v.into_echoes_share() * 1e6) / 1e6;
  j["echo_overlap"] = v.echo_overlap();
  return j.dump(2) + "\n";
}

std::string verification_text(const Verification& v, const std::string& filter) {
  std::ostringstream os;
  os << "Replayed " << v.cycles << " cycles through the localization core (filter: " << filter
     << "): " << v.fixes << " usable fixes.\n";
  os << "Cycle outcomes:";
  for (const auto& [name, n] : v.statuses) os << " " << name << " " << n << ";";
  if (v.echo_overlap()) os << "\n" << echo_overlap_warning(v);
  os << "\n";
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
  os << "\nError against the truth (mm)   fixes     p50    p90    p99    max    mean   ≤ 1 cm   ≤ 2 cm    RMSE / CRLB\n";
  row("all fixes", *v.all);
  row("where the plan localizes", *v.localizable);
  row("  of those, settled", *v.settled);
  for (const auto& r : v.rooms) row(("room " + geometry::printable(r.id)).c_str(), r.stats);
  os << "\nCRLB: the Cramér–Rao bound at the true positions for the beacons each fix used, as an RMSE.\n";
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
