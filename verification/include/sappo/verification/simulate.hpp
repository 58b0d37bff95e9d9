// Synthetic time-of-flight logs (docs/spec.md §11; seed §11-§13): what the beacons of a plan
// would report to a robot moving along a path, burst by burst.
//
// Every beacon that hears the robot (the coverage engine's model, coverage::Scene::hears) times
// the real geometry: the shortest path between the robot's nearest emitter (its heading
// matters) and the beacon's nearest receiver (seed §12), at the speed of sound of the moment.
// On top of that, each effect can be switched off: Gaussian jitter, late detections that slip
// whole 40 kHz cycles, first-order wall reflections (image sources) where the direct path is
// blocked, echoes of the previous burst under the confirmation algorithm, lost reply packets,
// and a slow temperature drift. The same seed always gives the same log.
#pragma once

#include "sappo/geometry/result.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sappo/coverage/scene.hpp"
#include "sappo/verification/logs.hpp"

namespace sappo::verification {

// The seed's two cycle algorithms (§11.1).
enum class CycleAlgorithm {
  echo_wait,     // a fixed cycle (min_cycle_ms) long enough for the echoes to die out
  confirmation,  // the next burst as soon as every hearing beacon has answered
  // confirmation, but the robot's core (Localizer::quiet_delay_s) holds the next burst until
  // no wall bounce of the last ones can reach a beacon before its direct path, as far as the
  // robot's last fix and the plan's walls tell
  quiet,
};

struct SimulationOptions {
  std::uint64_t seed = 1;
  CycleAlgorithm cycle = CycleAlgorithm::echo_wait;
  // Flights between the nearest emitter and the nearest receiver (seed §12). Off: between the
  // centres less both apothems as the core projects them, exactly the core's model
  // (Deployment::model_floor_distance_m: a noiseless log then gives exact fixes).
  bool transducer_geometry = true;
  double jitter_us = 25.0;                         // 1σ Gaussian timing noise (seed §13); 0: off
  double outlier_share = 0.10;                     // readings detected late (seed §13: about 10 %); 0: off
  int max_slip_cycles = 6;                         // a late detection slips 1..this many 25 µs carrier cycles
  bool reflections = true;                         // first-order wall reflections where the direct path is blocked
  double reflection_loss_db = 3.0;                 // lost at each wall bounce
  double absorption_db_per_m = 1.3;                // air at 40 kHz, 20 °C, 50 % RH (ISO 9613-1)
  double loss_share = 0.02;                        // reply packets lost on the radio; 0: off
  double drift_c_per_min = 0.0;                    // temperature drift; 0: off
  double reply_slot_ms = geometry::kReplySlot_ms;  // one reply with its ACK (confirmation cycles)
  // Confirmation cycles: after the last reply the robot waits a random 0..dither_ms more, so
  // that an echo of the previous burst does not land at the same range burst after burst.
  double dither_ms = 0.0;
  std::string robot = "R1";
  // A house of radio zones (more beacons than this, sappo firmware --zone-beacons): the quiet
  // cycle's robot hears only its zone's channel, as verify replays it (2..254).
  int zone_max_beacons = 254;

  bool IsValid(geometry::FieldError* error) const;
  // Every effect off: jitter, outliers, reflections, losses, drift, transducer geometry.
  static SimulationOptions noiseless();
  // These options with every effect off as noiseless() has them; the rest kept as they are
  // (seed, cycle, robot, dither, zones).
  SimulationOptions without_effects() const;
};

// Where the robot is: a path followed in time, or stations held for a number of bursts each
// (with a pause between them long enough for the core's filters to start afresh).
struct Trajectory {
  std::vector<PathPoint> path;
  bool stations = false;
  int bursts_per_station = 20;
  double pause_s = 5.0;
};

struct Simulation {
  std::vector<LogRow> log;
  std::vector<PathPoint> truth;  // one row per burst: where the robot was
  std::size_t bursts = 0;
};

// A simulation as it goes: each burst's truth and readings, handed on at once and not kept
// (sappo simulate writes them out: memory does not follow the bursts).
struct BurstSink {
  virtual ~BurstSink() = default;
  virtual void burst(const PathPoint& truth, const std::vector<LogRow>& readings) = 0;
};
struct SimulationSummary {
  std::size_t bursts = 0;
  std::size_t readings = 0;
  double first_t_s = 0.0, last_t_s = 0.0;  // the first and last burst's times
};
geometry::Result<SimulationSummary> simulate(const coverage::Scene& scene, const geometry::PlanFile& plan,
                                             const Trajectory& trajectory, const SimulationOptions& options,
                                             BurstSink& sink);

// The log, or why the plan does not fit the robot's header (then there is no log: the robot
// could not run this plan). The same as above, kept in memory.
geometry::Result<Simulation> simulate(const coverage::Scene& scene, const geometry::PlanFile& plan,
                                      const Trajectory& trajectory, const SimulationOptions& options);

// The first of the path's points where no robot can be, if any, and why: a robot is inside a
// room, or in an open doorway's passage through a thick wall (a path through a door crosses
// it), and never inside a piece of furniture or a pillar (an obstacle's footprint).
struct OffFloor {
  std::size_t index = 0;  // into the path
  std::string why;        // "(x, y) is ...", for a message that names the file and line
};
std::optional<OffFloor> first_off_floor(const coverage::Scene& scene, const std::vector<PathPoint>& path);

// Generated trajectories over a house. `grid_stations`: one station at the centre of every
// navigable cell of a `spacing` grid, heading random. `random_walk`: from a random navigable
// point at up to `speed_mps` for `duration_s`, driven like a robot (it wanders, brakes at
// walls at 0.5 m/s², turns on the spot at 90°/s, drives off), through open doors, never closer
// to a wall or furniture than the robot's radius.
Trajectory grid_stations(const coverage::Scene& scene, double spacing_m, int bursts, std::uint64_t seed);
// How many cells grid_stations lays over the house at this spacing, counted without making them.
double grid_station_cells(const coverage::Scene& scene, double spacing_m);
Trajectory random_walk(const coverage::Scene& scene, double speed_mps, double duration_s, std::uint64_t seed);

// What the generated trajectories may ask for (sappo simulate --path grid:SPACING with
// --bursts, walk:SPEED with --duration), checked before any is made.
struct TrajectoryOptions {
  int bursts_per_station = 20;  // grid_stations: 1..kMaxBurstsPerStation
  double duration_s = 120.0;    // random_walk: (0, geometry::limits::kMaxPathSpan_s], a path file's span
  static constexpr int kMaxBurstsPerStation = 100000;
  static constexpr double kMinSpacing_m = 0.01, kMaxSpacing_m = 100.0;  // grid_stations
  static constexpr double kMinSpeed_mps = 1e-3, kMaxSpeed_mps = 20.0;   // random_walk
  bool IsValid(geometry::FieldError* error) const;
};

// The size of one simulation, bounded before anything is made: what is too large, for a
// message that starts with what asked for it, or an empty string when nothing is.
// Stations `spacing_m` apart over the house (grid_station_cells) past geometry::limits::kMaxGridCells:
// "the grid over the house has N cells, more than the limit of M".
std::string grid_stations_problem(const coverage::Scene& scene, double spacing_m);
// About `bursts` bursts (stations × bursts, or a path's span over the shortest cycle: the echo
// wait's exactly; the confirmation cycles are rarely shorter, and simulate() stops at the limit
// if they are) past geometry::limits::kMaxBursts: "needs about N bursts, more than the limit of M
// for one simulation".
std::string bursts_problem(double bursts);

}  // namespace sappo::verification
