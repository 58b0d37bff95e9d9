#include "sappo/firmware_config/deployment.hpp"

#include <cmath>
#include <sstream>
#include <utility>
#include <variant>

#include "model.hpp"
#include "sappo/core/ranging.hpp"
#include "sappo/core/tables.hpp"

namespace sappo::firmware_config {

namespace {

// The FirmwareModel's integers as the core's table source (core/tables.hpp): the numbers the
// robot's header carries, read by the very function the robot reads its header with.
struct ModelTables {
  const detail::FirmwareModel& m;

  core::TableRobot robot() const {
    return {m.emitter_z_mm, m.ring_sides, m.ring_side_um, m.ring_gap_um, m.receiver_faces, m.receiver_side_um,
            m.robot_radius_mm, m.emitter_cone_cdeg, m.emitter_tilt_cdeg};
  }
  int openings() const { return static_cast<int>(m.openings.size()); }
  const std::int32_t* opening_mm(int i) const { return m.openings[static_cast<std::size_t>(i)].mm; }
  int obstacles() const { return static_cast<int>(m.obstacles.size()); }
  core::TableObstacle obstacle(int k) const {
    const auto& o = m.obstacles[static_cast<std::size_t>(k)];
    return {{static_cast<int>(o.vertices_mm.size() / 2), o.vertices_mm.data()}, o.height_mm, o.base_mm};
  }
  int rooms() const { return static_cast<int>(m.rooms.size()); }
  core::TablePolygon room(int r) const {
    const auto& v = m.rooms[static_cast<std::size_t>(r)].vertices_mm;
    return {static_cast<int>(v.size() / 2), v.data()};
  }
  int beacons() const { return static_cast<int>(m.beacons.size()); }
  core::TableBeacon beacon(int i) const {
    const auto& b = m.beacons[static_cast<std::size_t>(i)];
    return {b.id, b.room, b.transducers, b.x_mm, b.y_mm, b.z_mm, b.yaw_cdeg, b.arc_cdeg, b.range_mm,
            b.latency_us, b.cone_cdeg, b.tilt_cdeg};
  }
};

std::string plan_file_name(const geometry::PlanFile& plan) {
  return plan.floorplan.source.empty() ? "(plan)" : plan.floorplan.source;
}

// Where in the plan a table's entry came from, for messages.
std::string plan_path(const detail::FirmwareModel& m, const core::TableError& e) {
  const std::string table = e.table ? e.table : "deployment";
  const auto i = static_cast<std::size_t>(e.index);
  if (table == "rooms") return "floorplan.rooms[" + std::to_string(e.index) + "]";
  if (table == "openings") return "floorplan.openings";
  if (table == "obstacles") return "floorplan.rooms[" + std::to_string(m.obstacles[i].room) + "].obstacles";
  if (table == "beacons") return "beacons[" + std::to_string(e.index) + "]";
  return "(plan)";
}

}  // namespace

template <class T>
std::optional<geometry::Diagnostic> build_deployment(const geometry::PlanFile& plan,
                                                     core::Deployment<T, HostLimits>* out) {
  std::vector<geometry::Diagnostic> warnings;
  auto built = detail::build_model(plan, FirmwareOptions(), &warnings);
  if (auto* error = std::get_if<geometry::Diagnostic>(&built)) return *error;
  const detail::FirmwareModel& m = std::get<detail::FirmwareModel>(built);
  core::TableError error;
  if (core::load_tables(ModelTables{m}, out, &error)) return std::nullopt;
  return geometry::Diagnostic{plan_file_name(plan), plan_path(m, error), error.why ? error.why : "rejected by the core"};
}

template std::optional<geometry::Diagnostic> build_deployment(const geometry::PlanFile&, HostDeployment*);
template std::optional<geometry::Diagnostic> build_deployment(const geometry::PlanFile&, RobotDeployment*);

core::LocalizerOptions<double> localizer_options(const geometry::PlanFile& plan) {
  std::vector<geometry::Diagnostic> warnings;
  auto built = detail::build_model(plan, FirmwareOptions(), &warnings);
  // A plan the headers refuse (build_deployment says why) has no options of its own.
  if (std::holds_alternative<geometry::Diagnostic>(built)) return core::LocalizerOptions<double>{};
  const detail::FirmwareModel& m = std::get<detail::FirmwareModel>(built);
  return core::table_options<double>({m.temperature_cdegc, m.humidity_permille, m.sigma_tof_ns, m.hdop_max_milli});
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
