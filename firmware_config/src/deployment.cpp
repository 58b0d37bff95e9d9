#include "sappo/firmware_config/deployment.hpp"

#include <cmath>
#include <sstream>
#include <utility>
#include <variant>

#include "model.hpp"
#include "sappo/core/ranging.hpp"

namespace sappo::firmware_config {

// The same conversions as sappo_deployment::load() in the robot header, in double for the tool
// or float as the robot computes.
template <class T>
std::optional<geometry::Diagnostic> build_deployment(const geometry::PlanFile& plan,
                                                     core::Deployment<T, HostLimits>* out) {
  std::vector<geometry::Diagnostic> warnings;
  auto built = detail::build_model(plan, FirmwareOptions(), &warnings);
  if (auto* error = std::get_if<geometry::Diagnostic>(&built)) return *error;
  const detail::FirmwareModel& m = std::get<detail::FirmwareModel>(built);
  const std::string file = plan.floorplan.source.empty() ? "(plan)" : plan.floorplan.source;
  auto fail = [&](const std::string& path, const char* why) {
    return geometry::Diagnostic{file, path, why ? why : "rejected by the core"};
  };
  out->clear();
  out->emitter_z_m = static_cast<T>(m.emitter_z_mm) / T(1000);
  out->ring.sides = m.ring_sides;
  out->ring.side_m = static_cast<T>(m.ring_side_um) / T(1e6);
  out->ring.gap_m = static_cast<T>(m.ring_gap_um) / T(1e6);
  out->receivers.faces_per_turn = m.receiver_faces;
  out->receivers.side_m = static_cast<T>(m.receiver_side_um) / T(1e6);
  const char* why = nullptr;
  for (std::size_t r = 0; r < m.rooms.size(); ++r) {
    const auto& mm = m.rooms[r].vertices_mm;
    const auto vertex = [&mm](int i) {
      const auto k = 2 * static_cast<std::size_t>(i);
      return core::Vec2<T>{static_cast<T>(mm[k]) / T(1000), static_cast<T>(mm[k + 1]) / T(1000)};
    };
    if (!out->add_room_with(static_cast<int>(mm.size() / 2), vertex, &why)) {
      return fail("floorplan.rooms[" + std::to_string(r) + "]", why);
    }
  }
  out->robot_radius_m = static_cast<T>(m.robot_radius_mm) / T(1000);
  out->emitter_cone_rad = static_cast<T>(m.emitter_cone_cdeg) * core::kPi<T> / T(18000);
  out->emitter_tilt_rad = static_cast<T>(m.emitter_tilt_cdeg) * core::kPi<T> / T(18000);
  for (std::size_t i = 0; i < m.openings.size(); ++i) {
    const auto& o = m.openings[i].mm;
    if (!out->add_opening(core::Vec2<T>{static_cast<T>(o[0]) / T(1000), static_cast<T>(o[1]) / T(1000)}, core::Vec2<T>{static_cast<T>(o[2]) / T(1000), static_cast<T>(o[3]) / T(1000)}, &why)) {
      return fail("floorplan.openings", why);
    }
  }
  for (const auto& ob : m.obstacles) {
    const auto& mm = ob.vertices_mm;
    const auto vertex = [&mm](int i) {
      const auto k = 2 * static_cast<std::size_t>(i);
      return core::Vec2<T>{static_cast<T>(mm[k]) / T(1000), static_cast<T>(mm[k + 1]) / T(1000)};
    };
    if (!out->add_obstacle_with(static_cast<int>(mm.size() / 2), vertex, static_cast<T>(ob.height_mm) / T(1000), &why)) {
      return fail("floorplan.rooms[" + std::to_string(ob.room) + "].obstacles", why);
    }
  }
  for (std::size_t i = 0; i < m.beacons.size(); ++i) {
    const auto& b = m.beacons[i];
    core::BeaconSite<T> site;
    site.id = b.id;
    site.position_m = {static_cast<T>(b.x_mm) / T(1000), static_cast<T>(b.y_mm) / T(1000)};
    site.z_m = static_cast<T>(b.z_mm) / T(1000);
    site.yaw_rad = static_cast<T>(b.yaw_cdeg) * core::kPi<T> / T(18000);
    site.arc_rad = static_cast<T>(b.arc_cdeg) * core::kPi<T> / T(18000);
    site.transducers = b.transducers;
    site.range_m = static_cast<T>(b.range_mm) / T(1000);
    site.latency_us = static_cast<T>(b.latency_us);
    site.room = b.room;
    site.cone_rad = static_cast<T>(b.cone_cdeg) * core::kPi<T> / T(18000);
    site.tilt_rad = static_cast<T>(b.tilt_cdeg) * core::kPi<T> / T(18000);
    if (!out->add_beacon(site, &why)) return fail("beacons[" + std::to_string(i) + "]", why);
  }
  if (!out->IsValid(&why)) return fail("(plan)", why);
  return std::nullopt;
}

template std::optional<geometry::Diagnostic> build_deployment(const geometry::PlanFile&, HostDeployment*);
template std::optional<geometry::Diagnostic> build_deployment(const geometry::PlanFile&, RobotDeployment*);

core::LocalizerOptions<double> localizer_options(const geometry::PlanFile& plan) {
  // Rounded as the robot header rounds them (SAPPO_SIGMA_TOF_NS, _TEMPERATURE_CDEGC, ...).
  const auto& sys = plan.floorplan.system;
  const double temperature_c = std::nearbyint(sys.temperature_c * 100.0) / 100.0;
  core::LocalizerOptions<double> o;
  o.sigma_range_m = std::nearbyint(sys.sigma_tof_us * 1000.0) * 1e-9 * core::speed_of_sound(temperature_c);
  o.humidity_pct = sys.humidity_pct ? std::nearbyint(*sys.humidity_pct * 10.0) / 10.0 : -1.0;
  o.max_hdop = std::nearbyint(sys.hdop_max * 1000.0) / 1000.0;
  return o;
}

namespace {
constexpr std::pair<const char*, core::RangeFilter> kFilters[] = {
    {"none", core::RangeFilter::kNone},     {"ma", core::RangeFilter::kMovingAverage},
    {"median", core::RangeFilter::kMedian}, {"ema", core::RangeFilter::kEma},
    {"kalman", core::RangeFilter::kKalman}, {"track", core::RangeFilter::kTrack},
    {"motion", core::RangeFilter::kMotion}};
}  // namespace

const char* const kFilterNames = "none, ma, median, ema, kalman, track or motion";

bool motion_max_sigma_in_range(double m) { return m >= 0.0 && m <= 1.0; }

std::string motion_max_sigma_rule() {
  std::ostringstream rule;
  rule << "a fix whose own 1σ exceeds this many metres, or whose prediction's exceeded "
       << core::LocalizerOptions<double>::kMotionPriorSigmaRatio
       << " times it, is 'uncertain', not usable; 0: never (default "
       << core::LocalizerOptions<double>{}.motion_max_sigma_m << ")";
  return rule.str();
}

bool motion_late_share_in_range(double s) { return s >= 0.0 && s <= 0.5; }

std::string motion_late_share_rule() {
  const core::LocalizerOptions<double> o;
  std::ostringstream rule;
  rule << "the share of readings that come late by 1-" << o.late_cycles
       << " carrier cycles (seed: about one in ten); the filter counts each range by the chance that it is not "
          "one; in [0, 0.5], 0: off (default "
       << o.motion_late_share << ")";
  return rule.str();
}

std::optional<core::RangeFilter> filter_from_name(const std::string& name) {
  for (const auto& [n, f] : kFilters) {
    if (name == n) return f;
  }
  return std::nullopt;
}

const char* filter_name(core::RangeFilter filter) {
  for (const auto& [n, f] : kFilters) {
    if (filter == f) return n;
  }
  return "unknown";
}

}  // namespace sappo::firmware_config
