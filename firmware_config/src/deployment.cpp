#include "sappo/firmware_config/deployment.hpp"

#include <cmath>
#include <sstream>
#include <utility>
#include <variant>

#include "model.hpp"
#include "model_tables.hpp"
#include "sappo/core/ranging.hpp"
#include "sappo/core/tables.hpp"

namespace sappo::firmware_config {

namespace {

using detail::ModelTables;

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
  if (m.zones.size() > 1) {
    return geometry::Diagnostic{plan_file_name(plan), "beacons",
                                "the plan has " + std::to_string(m.beacons.size()) + " beacons, in " +
                                    std::to_string(m.zones.size()) + " radio zones of their own ids (more than " +
                                    std::to_string(kMaxBeacons) +
                                    "): one table holds one zone; build each zone's "
                                    "(build_zone_deployment), as simulate and verify do"};
  }
  core::TableError error;
  if (core::load_tables(ModelTables{m}, out, &error)) return std::nullopt;
  return geometry::Diagnostic{plan_file_name(plan), plan_path(m, error),
                              error.why ? error.why : "rejected by the core"};
}

template std::optional<geometry::Diagnostic> build_deployment(const geometry::PlanFile&, HostDeployment*);
template std::optional<geometry::Diagnostic> build_deployment(const geometry::PlanFile&, RobotDeployment*);

geometry::Result<std::vector<RadioZone>> radio_zones(const geometry::PlanFile& plan, const FirmwareOptions& options) {
  geometry::Result<std::vector<RadioZone>> out;
  auto built = detail::build_model(plan, options, &out.warnings);
  if (auto* error = std::get_if<geometry::Diagnostic>(&built)) {
    out.error = *error;
    return out;
  }
  std::vector<RadioZone> zones;
  for (const auto& z : std::get<detail::FirmwareModel>(built).zones) {
    RadioZone rz;
    rz.channel = z.channel;
    rz.rooms.assign(z.rooms.begin(), z.rooms.end());
    rz.members.assign(z.members.begin(), z.members.end());
    rz.home = static_cast<int>(z.home);
    zones.push_back(std::move(rz));
  }
  out.value = std::move(zones);
  return out;
}

namespace {

template <class T>
std::optional<geometry::Diagnostic> load_zone(const geometry::PlanFile& plan, const detail::FirmwareModel& m, int zone,
                                              core::Deployment<T, HostLimits>* out) {
  if (zone < 0 || static_cast<std::size_t>(zone) >= m.zones.size()) {
    return geometry::Diagnostic{plan_file_name(plan), "beacons", "no radio zone " + std::to_string(zone)};
  }
  core::TableError error;
  const auto& members = m.zones[static_cast<std::size_t>(zone)].members;
  if (core::load_tables(ModelTables{m, &members}, out, &error)) return std::nullopt;
  if (error.table && std::string(error.table) == "beacons")
    error.index = members[static_cast<std::size_t>(error.index)];
  return geometry::Diagnostic{plan_file_name(plan), plan_path(m, error),
                              error.why ? error.why : "rejected by the core"};
}

}  // namespace

template <class T>
std::optional<geometry::Diagnostic> build_zone_deployment(const geometry::PlanFile& plan,
                                                          const FirmwareOptions& options, int zone,
                                                          core::Deployment<T, HostLimits>* out) {
  std::vector<geometry::Diagnostic> warnings;
  auto built = detail::build_model(plan, options, &warnings);
  if (auto* error = std::get_if<geometry::Diagnostic>(&built)) return *error;
  return load_zone(plan, std::get<detail::FirmwareModel>(built), zone, out);
}

std::optional<geometry::Diagnostic> build_zone_deployments(const geometry::PlanFile& plan,
                                                           const FirmwareOptions& options,
                                                           std::vector<std::unique_ptr<HostDeployment>>* out) {
  std::vector<geometry::Diagnostic> warnings;
  auto built = detail::build_model(plan, options, &warnings);
  if (auto* error = std::get_if<geometry::Diagnostic>(&built)) return *error;
  const auto& m = std::get<detail::FirmwareModel>(built);
  out->clear();
  for (std::size_t z = 0; z < m.zones.size(); ++z) {
    out->push_back(std::make_unique<HostDeployment>());
    if (auto error = load_zone(plan, m, static_cast<int>(z), out->back().get())) return error;
  }
  return std::nullopt;
}

template std::optional<geometry::Diagnostic> build_zone_deployment(const geometry::PlanFile&, const FirmwareOptions&,
                                                                   int, HostDeployment*);
template std::optional<geometry::Diagnostic> build_zone_deployment(const geometry::PlanFile&, const FirmwareOptions&,
                                                                   int, RobotDeployment*);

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
