#include "sappo/verification/simulate.hpp"
#include "sappo/geometry/text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>

#include "sappo/core/apothem.hpp"
#include "sappo/geometry/limits.hpp"
#include "sappo/core/ranging.hpp"
#include "sappo/coverage/grid.hpp"
#include "sappo/coverage/hearing.hpp"
#include "sappo/firmware_config/deployment.hpp"
#include "sappo/firmware_config/firmware.hpp"
#include "sappo/geometry/walls.hpp"
#include "sappo/verification/verify.hpp"

namespace sappo::verification {

// The plan as the robot's core has it: the firmware headers' own conversion.
using firmware_config::build_deployment;
using firmware_config::HostDeployment;
using firmware_config::HostFix;
using firmware_config::HostLocalizer;
using firmware_config::localizer_options;
namespace {

using geometry::Vec2;
constexpr double kPi = geometry::kPi;

// A 64-bit generator with our own uniform and normal draws: std::mt19937_64 is specified
// bit for bit, the standard distributions are not, and logs must not change between libraries.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u = uniform();
    while (u <= 0.0) u = uniform();
    const double v = uniform();
    const double r = std::sqrt(-2.0 * std::log(u));
    spare_ = r * std::sin(2.0 * kPi * v);
    has_spare_ = true;
    return r * std::cos(2.0 * kPi * v);
  }
  int integer(int lo, int hi) {  // inclusive
    return lo + static_cast<int>(std::floor(uniform() * (hi - lo + 1)));
  }

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

// One 40 kHz carrier cycle: a late detection slips whole cycles.
constexpr double kCarrierCycle_us = 25.0;

double path_loss_db(double slant_m, double absorption_db_per_m) {
  return 20.0 * std::log10(std::max(slant_m, 1e-3)) + absorption_db_per_m * slant_m;
}

struct SimulatedBeacon {
  const geometry::Beacon* beacon;
  coverage::HearingGeometry hearing;
  core::BeaconSite<double> site;
  double timeout_us;
  const HostDeployment* table;  // its home zone's (the whole plan's in a house of one zone)
  int index;                    // in that table
};

// The first-order reflections of the path from p to beacon b off every wall (image sources):
// unfolded horizontal lengths (centre to centre), for the paths the beacon can hear and that
// are loud enough.
std::vector<double> reflections(const coverage::Scene& scene, const SimulatedBeacon& m, Vec2 p,
                                const SimulationOptions& o) {
  std::vector<double> out;
  const Vec2 b = m.beacon->position();
  const double dz = m.beacon->z - scene.system().emitter_height_m;
  const double budget = path_loss_db(m.beacon->range_m, o.absorption_db_per_m);
  for (const auto& w : scene.walls()) {
    const Vec2 d = w.b - w.a;
    const double len = geometry::norm(d);
    if (len < 0.02) continue;
    const double sp = geometry::cross(d, p - w.a), sb = geometry::cross(d, b - w.a);
    if (!(sp * sb > 0.0)) continue;  // a mirror needs both on the same side
    const Vec2 u = (1.0 / len) * d;
    const Vec2 foot = w.a + geometry::dot(p - w.a, u) * u;
    const Vec2 image = 2.0 * foot - p;
    // The beacon sees the image in the direction of the bounce, at the unfolded distance.
    if (!coverage::heard_ignoring_sight(m.hearing, image)) continue;
    // Where the path meets the wall: on the segment b → image, inside the wall (1 cm margin).
    const double si = geometry::cross(d, image - w.a);
    const double t = sb / (sb - si);
    const Vec2 q = b + t * (image - b);
    const double along = geometry::dot(q - w.a, u);
    if (along < 0.01 || along > len - 0.01) continue;
    const double horizontal = geometry::distance(b, image);
    const double slant = std::hypot(horizontal, dz);
    if (path_loss_db(slant, o.absorption_db_per_m) + o.reflection_loss_db > budget) continue;
    // Both legs clear of other walls (stopping a millimetre short of the bounce) and of tall
    // furniture: the unfolded ray falls from the beacon's height to the emitter's, so it meets
    // the wall at the height a fraction t of the way down.
    const Vec2 qb = q + (1e-3 / std::max(geometry::distance(q, b), 1e-9)) * (b - q);
    const Vec2 qp = q + (1e-3 / std::max(geometry::distance(q, p), 1e-9)) * (p - q);
    if (scene.wall_between(b, qb, 0.0101) || scene.wall_between(p, qp, 0.0)) continue;
    const double zq = m.beacon->z - dz * t;
    if (scene.obstacle_between(b, m.beacon->z, q, zq) ||
        scene.obstacle_between(q, zq, p, scene.system().emitter_height_m)) {
      continue;
    }
    out.push_back(horizontal);
  }
  return out;
}

}  // namespace

bool SimulationOptions::IsValid(geometry::FieldError* error) const {
  auto fail = [&](const std::string& field, const std::string& rule) {
    if (error) *error = {field, rule};
    return false;
  };
  if (!(jitter_us >= 0.0 && jitter_us <= 1e4))
    return fail("jitter_us", "must be in [0, 10000], got " + geometry::general(jitter_us));
  if (!(outlier_share >= 0.0 && outlier_share <= 1.0))
    return fail("outlier_share", "must be in [0, 1], got " + geometry::general(outlier_share));
  if (max_slip_cycles < 1 || max_slip_cycles > 100)
    return fail("max_slip_cycles", "must be in 1..100, got " + std::to_string(max_slip_cycles));
  if (!(loss_share >= 0.0 && loss_share <= 1.0))
    return fail("loss_share", "must be in [0, 1], got " + geometry::general(loss_share));
  if (!(reflection_loss_db >= 0.0))
    return fail("reflection_loss_db", "must be >= 0, got " + geometry::general(reflection_loss_db));
  if (!(absorption_db_per_m >= 0.0))
    return fail("absorption_db_per_m", "must be >= 0, got " + geometry::general(absorption_db_per_m));
  if (!std::isfinite(drift_c_per_min) || std::abs(drift_c_per_min) > 10.0) {
    return fail("drift_c_per_min", "must be within ±10 °C per minute, got " + geometry::general(drift_c_per_min));
  }
  if (!(reply_slot_ms >= 0.0 && reply_slot_ms <= 100.0))
    return fail("reply_slot_ms", "must be in [0, 100], got " + geometry::general(reply_slot_ms));
  if (!(dither_ms >= 0.0 && dither_ms <= 100.0))
    return fail("dither_ms", "must be in [0, 100], got " + geometry::general(dither_ms));
  if (zone_max_beacons < 2 || zone_max_beacons > 254)
    return fail("zone_max_beacons", "must be 2..254, got " + std::to_string(zone_max_beacons));
  if (robot.empty() || robot.find(',') != std::string::npos) return fail("robot", "a name without commas");
  // It goes into every row of the log: a newline would start a row of its own.
  if (auto problem = geometry::name_problem(robot); !problem.empty()) return fail("robot", problem);
  return true;
}

SimulationOptions SimulationOptions::noiseless() { return SimulationOptions{}.without_effects(); }

SimulationOptions SimulationOptions::without_effects() const {
  SimulationOptions o = *this;
  o.transducer_geometry = false;
  o.jitter_us = 0.0;
  o.outlier_share = 0.0;
  o.reflections = false;
  o.loss_share = 0.0;
  o.drift_c_per_min = 0.0;
  return o;
}

geometry::Result<Simulation> simulate(const coverage::Scene& scene, const geometry::PlanFile& plan,
                                      const Trajectory& trajectory, const SimulationOptions& o) {
  struct Keep : BurstSink {
    Simulation sim;
    void burst(const PathPoint& truth, const std::vector<LogRow>& readings) override {
      sim.log.insert(sim.log.end(), readings.begin(), readings.end());
      sim.truth.push_back(truth);
      ++sim.bursts;
    }
  } keep;
  auto done = simulate(scene, plan, trajectory, o, keep);
  if (!done.ok()) return geometry::Result<Simulation>::failure(*done.error);
  return geometry::Result<Simulation>::success(std::move(keep.sim));
}

geometry::Result<SimulationSummary> simulate(const coverage::Scene& scene, const geometry::PlanFile& plan,
                                             const Trajectory& trajectory, const SimulationOptions& o,
                                             BurstSink& sink) {
  using Out = geometry::Result<SimulationSummary>;
  SimulationSummary sim;
  // The core's own view of the hardware, so that a noiseless log matches its model exactly:
  // in a house of radio zones each beacon as the table of its home zone has it (the ring and
  // the receivers are the same in every table).
  auto made = RadioHouse::make(plan, o.zone_max_beacons);
  if (!made.ok()) return Out::failure(*made.error);
  const std::shared_ptr<const RadioHouse> house = *made.value;
  if (trajectory.path.empty()) return Out::success(sim);
  int unused = 0;
  const HostDeployment* deployment = &house->home_table(0, &unused);
  const auto& sys = scene.system();
  // A bounce's unfolded path less the apothems as the core takes them for one (its direction
  // at the beacon unknown: the receiver's whole apothem).
  const double ring_apothem = deployment->ring.mean_projected_apothem();
  const double apothems = ring_apothem + deployment->receivers.apothem();
  const double arc_margin = localizer_options(plan).arc_margin_rad;
  std::vector<SimulatedBeacon> beacons;
  for (std::size_t i = 0; i < plan.beacons.size(); ++i) {
    const auto& b = plan.beacons[i];
    // The beacons' own timeout, as their headers have it by default.
    const double timeout = firmware_config::tof_timeout_us(firmware_config::hearing_reach_m(b, sys), sys.latency_us,
                                                           firmware_config::FirmwareOptions{});
    int k = 0;
    const HostDeployment& table = house->home_table(static_cast<int>(i), &k);
    beacons.push_back({&b, coverage::hearing_geometry(b, sys), table.beacon(k), timeout, &table, k});
  }
  // Under the quiet cycle the robot runs its core as it goes, to know where it is.
  // (In a house of radio zones it hears only its zone's channel, as in verify's replay.)
  std::unique_ptr<Robot> robot;
  std::unique_ptr<HostFix> robot_fix;
  std::vector<int> robot_used;
  if (o.cycle == CycleAlgorithm::quiet) {
    robot = std::make_unique<Robot>(house, localizer_options(plan));
    robot_fix = std::make_unique<HostFix>();
  }
  Random rng(o.seed);
  const double humidity = sys.humidity_pct.value_or(-1.0);
  std::vector<std::vector<double>> echoes(beacons.size());  // previous burst's reflections
  std::vector<LogRow> rows;                                 // one burst's, handed to the sink
  double previous_t = -1e9;
  long long cycle = 0;

  auto burst = [&](double t, const PathPoint& at) -> double {
    const Vec2 p{at.x, at.y};
    const double temperature = sys.temperature_c + o.drift_c_per_min * (t - trajectory.path.front().t_s) / 60.0;
    const double c = humidity >= 0.0 ? core::speed_of_sound(temperature, humidity) : core::speed_of_sound(temperature);
    const double heading = geometry::deg_to_rad(at.heading_deg);
    rows.clear();
    double longest_us = 0.0;
    for (std::size_t i = 0; i < beacons.size(); ++i) {
      const SimulatedBeacon& m = beacons[i];
      const geometry::Beacon& b = *m.beacon;
      const double dz = b.z - sys.emitter_height_m;
      std::optional<double> slant;
      if (scene.hears(b, p)) {
        if (o.transducer_geometry) {
          slant = core::shortest_flight_m(deployment->ring, core::Vec2<double>{p.x, p.y}, heading,
                                          deployment->emitter_z_m, deployment->receivers, m.site.position_m, m.site.z_m,
                                          m.site.yaw_rad, m.site.arc_rad, m.site.transducers);
        } else {
          // The core's own model: both apothems projected on the line between the centres.
          const double floor_m =
              m.table->model_floor_distance_m(m.index, core::Vec2<double>{p.x, p.y}, ring_apothem, arc_margin);
          slant = std::hypot(std::max(floor_m, 0.0), dz);
        }
      }
      std::vector<double> bounces;
      if (o.reflections && (o.cycle != CycleAlgorithm::echo_wait || !slant)) {
        bounces = reflections(scene, m, p, o);
      }
      // Unfolded centre-to-centre paths; the transducers sit an apothem closer at each end.
      for (auto& h : bounces) h = std::hypot(std::max(h - apothems, 0.0), dz);
      // Without the direct path the beacon times the shortest loud-enough bounce.
      if (!slant && !bounces.empty()) slant = *std::min_element(bounces.begin(), bounces.end());
      double tof = slant ? *slant / c * 1e6 + m.site.latency_us : -1.0;
      // Under the confirmation algorithm an echo of the previous burst may still be in the
      // air: the beacon times whichever arrives first after the new sync (seed §11.1.2).
      for (double echo : echoes[i]) {
        const double early = (previous_t + echo / c - t) * 1e6;
        if (early > 0.0 && (tof < 0.0 || early < tof)) tof = early + m.site.latency_us;
      }
      echoes[i] = bounces;
      if (tof < 0.0) continue;
      if (o.jitter_us > 0.0) tof += o.jitter_us * rng.normal();
      if (o.outlier_share > 0.0 && rng.uniform() < o.outlier_share) {
        tof += kCarrierCycle_us * rng.integer(1, o.max_slip_cycles);
      }
      const bool lost = o.loss_share > 0.0 && rng.uniform() < o.loss_share;
      if (lost || !(tof > 0.0) || tof > m.timeout_us) continue;
      longest_us = std::max(longest_us, tof);
      rows.push_back({cycle, t, o.robot, static_cast<int>(i), tof, temperature});
    }
    previous_t = t;
    sink.burst({t, at.x, at.y, at.heading_deg}, rows);
    if (sim.bursts == 0) sim.first_t_s = t;
    sim.last_t_s = t;
    sim.readings += rows.size();
    ++sim.bursts;
    ++cycle;
    if (o.cycle == CycleAlgorithm::echo_wait) return sys.min_cycle_ms * 1e-3;
    if (robot) robot->update(t, rows.data(), rows.size(), robot_fix.get(), &robot_used);
    // Confirmation: the last reply ends the cycle; with no reply the robot waits the timeout.
    if (rows.empty()) return beacons.empty() ? sys.min_cycle_ms * 1e-3 : beacons[0].timeout_us * 1e-6;
    const double dither_s = o.dither_ms > 0.0 ? o.dither_ms * 1e-3 * rng.uniform() : 0.0;
    const double ready_s = longest_us * 1e-6 + static_cast<double>(rows.size()) * o.reply_slot_ms * 1e-3 + dither_s;
    return robot ? robot->localizer().quiet_delay_s(ready_s, sys.min_cycle_ms * 1e-3, temperature) : ready_s;
  };

  double t = trajectory.path.front().t_s;
  // The callers bound the bursts beforehand; confirmation cycles shorter than min_cycle_ms
  // could still exceed that bound, and time follows the bursts: stop at the limit.
  auto too_many = [&] {
    return Out::failure({"(simulation)", "bursts",
                         "the trajectory needs more than the limit of " + std::to_string(geometry::limits::kMaxBursts) +
                             " bursts for one simulation"});
  };
  if (trajectory.stations) {
    for (const auto& station : trajectory.path) {
      for (int k = 0; k < trajectory.bursts_per_station; ++k) {
        if (sim.bursts >= geometry::limits::kMaxBursts) return too_many();
        t += burst(t, station);
      }
      t += trajectory.pause_s;
    }
  } else {
    while (t <= trajectory.path.back().t_s) {
      if (sim.bursts >= geometry::limits::kMaxBursts) return too_many();
      t += burst(t, path_at(trajectory.path, t));
    }
  }
  return Out::success(sim);
}

namespace {

// Where the robot's centre may go in the house: every room's navigable region and the open
// passages through thick walls, on a fine grid.
struct Walkable {
  coverage::GridSpec grid;
  coverage::CellMask mask;
  bool at(Vec2 p) const {
    auto c = grid.cell_of(p);
    return c && mask.test(*c);
  }
};

// The random walk's robot: how hard it speeds up and brakes, and how fast it turns on the spot.
constexpr double kWalkAccel = 0.5;           // m/s²
constexpr double kWalkTurnRate = kPi / 2.0;  // rad/s, 90°/s

// The floor of an open opening through a thick wall, between the two rooms' polygons, and
// its two jambs.
struct Passage {
  geometry::Region floor;
  geometry::Segment jambs[2];
};

std::vector<Passage> passages(const geometry::FloorPlan& plan) {
  std::vector<Passage> out;
  for (const auto& o : plan.openings) {
    if (o.closed || o.wall_thickness_m <= 0.0) continue;
    const auto& first = plan.rooms[static_cast<std::size_t>(plan.room_index(o.rooms[0]))];
    const auto far = geometry::opening_far_side(o, first);
    out.push_back({geometry::Region::from_ring({o.segment.a, o.segment.b, far.b, far.a}),
                   {{o.segment.a, far.a}, {o.segment.b, far.b}}});
  }
  return out;
}

Walkable walkable(const coverage::Scene& scene, double cell) {
  std::vector<geometry::Region> parts;
  for (std::size_t r = 0; r < scene.room_count(); ++r) parts.push_back(scene.navigable(r));
  const double radius = scene.plan().system.robot_radius_m;
  for (const auto& p : passages(scene.plan())) {
    parts.push_back(difference(p.floor, geometry::Region::around_segments(p.jambs, radius)));
  }
  Walkable w;
  w.grid = coverage::grid_covering(scene.bounds(), cell);
  w.mask = coverage::rasterize(geometry::Region::union_all(parts), w.grid);
  return w;
}

}  // namespace

std::optional<OffFloor> first_off_floor(const coverage::Scene& scene, const std::vector<PathPoint>& path) {
  const auto doorways = passages(scene.plan());  // once, not per point
  struct Footprint {
    geometry::Region region;
    std::string name;
  };
  std::vector<Footprint> furniture;
  for (const auto& room : scene.plan().rooms) {
    for (std::size_t k = 0; k < room.obstacles.size(); ++k) {
      const auto& o = room.obstacles[k];
      furniture.push_back({geometry::Region::from_ring(o.polygon),
                           "obstacle " + (o.name.empty() ? "#" + std::to_string(k + 1) : "'" + o.name + "'") +
                               " of room '" + room.id + "'"});
    }
  }
  auto at = [](const Vec2& p) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "(%.3f, %.3f)", p.x, p.y);
    return std::string(buf);
  };
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Vec2 p{path[i].x, path[i].y};
    bool on = false;
    for (std::size_t r = 0; r < scene.room_count() && !on; ++r) on = scene.room_region(r).contains(p);
    for (std::size_t k = 0; k < doorways.size() && !on; ++k) on = doorways[k].floor.contains(p);
    if (!on) return OffFloor{i, at(p) + " is outside every room and open doorway"};
    for (const auto& f : furniture) {
      if (f.region.contains(p)) return OffFloor{i, at(p) + " is inside " + f.name + ": no robot can be there"};
    }
  }
  return std::nullopt;
}

double grid_station_cells(const coverage::Scene& scene, double spacing) {
  const auto box = scene.bounds();
  if (box.empty()) return 0.0;
  return (std::ceil((box.max.x - box.min.x) / spacing) + 1.0) * (std::ceil((box.max.y - box.min.y) / spacing) + 1.0);
}

bool TrajectoryOptions::IsValid(geometry::FieldError* error) const {
  auto fail = [&](const std::string& field, const std::string& rule) {
    if (error) *error = {field, rule};
    return false;
  };
  if (bursts_per_station < 1 || bursts_per_station > kMaxBurstsPerStation)
    return fail("bursts_per_station", "must be in 1.." + std::to_string(kMaxBurstsPerStation));
  if (!(duration_s > 0.0 && duration_s <= geometry::limits::kMaxPathSpan_s))
    return fail("duration_s", "must be in (0, " + geometry::general(geometry::limits::kMaxPathSpan_s) + "] s");
  return true;
}

std::string grid_stations_problem(const coverage::Scene& scene, double spacing_m) {
  const double cells = grid_station_cells(scene, spacing_m);
  if (!(cells > geometry::limits::kMaxGridCells)) return "";
  return "the grid over the house " + geometry::limits::over_limit("cells", cells, geometry::limits::kMaxGridCells);
}

std::string bursts_problem(double bursts) {
  if (!(bursts > static_cast<double>(geometry::limits::kMaxBursts))) return "";
  return "needs about " + geometry::general(bursts, 4) + " bursts, more than the limit of " +
         std::to_string(geometry::limits::kMaxBursts) + " for one simulation";
}

Trajectory grid_stations(const coverage::Scene& scene, double spacing, int bursts, std::uint64_t seed) {
  Trajectory tr;
  tr.stations = true;
  tr.bursts_per_station = bursts;
  const auto grid = coverage::grid_covering(scene.bounds(), spacing);
  std::vector<geometry::Region> nav;
  for (std::size_t r = 0; r < scene.room_count(); ++r) nav.push_back(scene.navigable(r));
  const auto mask = coverage::rasterize(geometry::Region::union_all(nav), grid);
  Random rng(seed ^ 0x5EEDull);
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) {
      if (!mask.test(grid.index(i, j))) continue;
      const Vec2 p = grid.centre(i, j);
      tr.path.push_back({0.0, p.x, p.y, 360.0 * rng.uniform()});
    }
  }
  return tr;
}

Trajectory random_walk(const coverage::Scene& scene, double speed, double duration, std::uint64_t seed) {
  Trajectory tr;
  const Walkable w = walkable(scene, 0.05);
  std::vector<std::size_t> cells;
  for (std::size_t c = 0; c < w.grid.size(); ++c) {
    if (w.mask.test(c)) cells.push_back(c);
  }
  if (cells.empty()) return tr;
  Random rng(seed ^ 0xA11Cull);
  const std::size_t start = cells[static_cast<std::size_t>(rng.uniform() * static_cast<double>(cells.size()))];
  Vec2 p = w.grid.centre(static_cast<int>(start % static_cast<std::size_t>(w.grid.nx)),
                         static_cast<int>(start / static_cast<std::size_t>(w.grid.nx)));
  const double dt = 0.1;
  // Whether the robot's centre can go straight from p to q.
  auto open = [&](Vec2 q) { return w.at(q) && !scene.wall_between(p, q, 0.0); };
  // Whether the robot can drive `distance` straight ahead from p on `heading`.
  auto clear = [&](double heading, double distance) {
    const Vec2 u{std::cos(heading), std::sin(heading)};
    for (double s = std::min(0.01, distance);; s = std::min(s + 0.01, distance)) {
      if (!open(p + s * u)) return false;
      if (s >= distance) return true;
    }
  };
  // A robot drives like one: it speeds up and slows down at kWalkAccel, and where a wall or a
  // doorway's post comes within its stopping distance it brakes, stops, turns on the spot at
  // kWalkTurnRate to a new heading with room ahead, and drives off.
  auto new_heading = [&](double current) {
    for (int attempt = 0; attempt < 64; ++attempt) {
      const double h = 2.0 * kPi * rng.uniform();
      if (clear(h, attempt < 48 ? 0.3 : speed * dt)) return h;
    }
    return current + kPi;
  };
  double heading = new_heading(0.0);
  double v = 0.0;
  double target = heading;
  bool turning = false;
  for (double t = 0.0; t <= duration + 1e-9; t += dt) {
    tr.path.push_back({t, p.x, p.y, geometry::rad_to_deg(heading)});
    if (turning) {
      const double left = std::remainder(target - heading, 2.0 * kPi);
      const double step = kWalkTurnRate * dt;
      heading = std::abs(left) <= step ? target : heading + std::copysign(step, left);
      turning = heading != target;
      continue;
    }
    // Wander: a random turn rate of about 30°/s while driving, unless it steers at a wall
    // closer than the stopping distance (then straight on, braking if need be). The room
    // needed: the next step at the higher speed, and braking from there.
    const double up = std::min(v + kWalkAccel * dt, speed);
    const double ahead = up * dt + up * up / (2.0 * kWalkAccel) + 0.01;
    double h = v > 0.0 ? heading + 0.5 * std::sqrt(dt) * rng.normal() : heading;
    bool room = clear(h, ahead);
    if (!room) {
      h = heading;
      room = clear(h, ahead);
    }
    double v_next = room ? up : v - kWalkAccel * dt;
    if (v_next < 1e-9) v_next = 0.0;  // stopped (not a rounding residue of a speed)
    const Vec2 next = p + (v_next * dt) * Vec2{std::cos(h), std::sin(h)};
    if (v_next > 0.0 && open(next)) {
      p = next;
      heading = h;
      v = v_next;
    } else {
      v = 0.0;
    }
    if (v == 0.0) {
      target = new_heading(heading);
      turning = true;
    }
  }
  return tr;
}

}  // namespace sappo::verification
