// `sappo simulate PLAN --path PATH.csv -o LOG.csv`: a synthetic time-of-flight log
// (docs/spec.md §11, docs/verify.md).
#include <cstdio>
#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "flags.hpp"
#include "sappo/geometry/limits.hpp"
#include "sappo/geometry/text.hpp"
#include "sappo/verification/simulate.hpp"

namespace sappo::cli {
namespace {

// A number in (0, hi] for --path grid:S and walk:V.
double parse_positive(const std::string& text, const std::string& what, double lo, double hi, const char* unit) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !(v > 0.0) || !std::isfinite(v)) {
    throw UsageError(what + ": '" + text + "' is not a positive number");
  }
  if (v < lo || v > hi) {
    throw UsageError(what + ": must be in [" + geometry::general(lo) + ", " + geometry::general(hi) + "] " + unit +
                     ", got " + geometry::general(v));
  }
  return v;
}

// Bursts a simulation will make, known or bounded before any is made: stations × bursts, or
// the path's span over the shortest cycle (the echo wait's exactly; the confirmation cycles
// are rarely shorter, and simulate() stops at the limit if they are).
void check_bursts(double bursts, const std::string& what) {
  if (bursts > static_cast<double>(geometry::limits::kMaxBursts)) {
    throw UsageError(what + " needs about " + geometry::general(bursts, 4) + " bursts, more than the limit of " +
                     std::to_string(geometry::limits::kMaxBursts) + " for one simulation");
  }
}

Runner add_simulate_command(CLI::App& app, const GlobalOptions& global) {
  struct Args {
    std::string model;  // --model: empty keeps the floor plan's
    std::string plan;
    std::string beacons;
    std::string path;
    std::string out;
    std::string truth_out;
    int bursts = 20;  // the trajectories' own: the library takes them as given
    double duration_s = 120.0;
    std::string cycle = "echo";
    bool no_reflections = false;
    bool no_geometry = false;
    bool noiseless = false;
    verification::SimulationOptions options;  // the flags below write into it
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd =
      app.add_subcommand("simulate",
                         "A synthetic time-of-flight log of the plan's beacons for a robot on a path: the real "
                         "transducer geometry, jitter, late detections, wall reflections, lost replies.");
  add_plan_or_beacons(cmd, &args->plan, &args->beacons);
  cmd->add_option("--path", args->path,
                  "PATH.csv (t_s,x,y,heading_deg), grid:SPACING (stations on a grid, --bursts "
                  "each) or walk:SPEED (a random walk at SPEED m/s for --duration)")
      ->required();
  cmd->add_option("-o,--out", args->out, "LOG.csv to write")->required();
  cmd->add_option("--truth-out", args->truth_out,
                  "where the robot was at each burst (default: LOG.truth.csv beside LOG.csv)");
  auto flags = std::make_shared<BoundFlags>(cmd);
  flags->add("--seed", args->options.seed, "seed", "seed: the same seed gives the same log");
  cmd->add_option("--bursts", args->bursts, "bursts per grid station")->capture_default_str();
  cmd->add_option("--duration", args->duration_s, "seconds of random walk")->capture_default_str();
  cmd->add_option("--cycle", args->cycle,
                  "echo: wait for the echoes to die out (min_cycle_ms, 30 ms); confirm: next burst when "
                  "every beacon has answered (seed §11.1), so an echo of the previous burst may arrive "
                  "first (sappo verify warns); quiet: confirm, but the robot's core holds the burst "
                  "until no wall bounce of the last ones can beat a direct path")
      ->capture_default_str();
  CLI::Option* dither = flags->add("--dither-ms", args->options.dither_ms, "dither_ms",
                                   "confirm, quiet: after the last reply wait a random 0..MS ms more, so that an echo "
                                   "of the previous burst does not land at the same range burst after burst (0: off)");
  // The effects --noiseless turns off: given beside it, one of them would be silently dropped.
  const std::vector<CLI::Option*> effects = {
      flags->add("--jitter-us", args->options.jitter_us, "jitter_us", "1σ timing jitter (0: off)"),
      flags->add("--outliers", args->options.outlier_share, "outlier_share", "share of late detections (0: off)"),
      flags->add("--losses", args->options.loss_share, "loss_share", "share of lost reply packets (0: off)"),
      flags->add("--drift", args->options.drift_c_per_min, "drift_c_per_min",
                 "temperature drift, °C per minute (0: off)"),
      cmd->add_flag("--no-reflections", args->no_reflections, "no wall reflections"),
      cmd->add_flag("--no-transducer-geometry", args->no_geometry,
                    "flights between the centres less the apothems as the core projects them on the line between "
                    "the centres (the core's own model)")};
  cmd->add_flag("--noiseless", args->noiseless, "every effect off (refused beside a flag for one of them)");
  flags->add("--robot", args->options.robot, "robot", "robot name in the log");
  flags->add("--zone-beacons", args->options.zone_max_beacons, "zone_max_beacons",
             "a house of radio zones, --cycle quiet: the most beacons a zone's table holds, as sappo firmware "
             "--zone-beacons made the robot's header (2..254)");
  add_model_flag(cmd, args->model);
  return [cmd, args, flags, dither, effects, &global]() -> int {
    if (!cmd->parsed()) return -1;
    verification::SimulationOptions o = args->options;
    for (const CLI::Option* effect : effects) {
      if (args->noiseless && effect->count() > 0) {
        throw UsageError("--noiseless: turns every effect off, so " + effect->get_name() +
                         " would be ignored; give one or the other");
      }
    }
    if (args->noiseless) {
      o = verification::SimulationOptions::noiseless();
      o.seed = args->options.seed;
      o.robot = args->options.robot;
      o.dither_ms = args->options.dither_ms;
      o.zone_max_beacons = args->options.zone_max_beacons;
    } else {
      o.reflections = !args->no_reflections;
      o.transducer_geometry = !args->no_geometry;
    }
    if (args->cycle == "echo") {
      o.cycle = verification::CycleAlgorithm::echo_wait;
    } else if (args->cycle == "confirm") {
      o.cycle = verification::CycleAlgorithm::confirmation;
    } else if (args->cycle == "quiet") {
      o.cycle = verification::CycleAlgorithm::quiet;
    } else {
      throw UsageError("--cycle: must be echo, confirm or quiet, got '" + args->cycle + "'");
    }
    if (o.cycle == verification::CycleAlgorithm::echo_wait && dither->count() > 0 && o.dither_ms != 0.0) {
      throw UsageError("--dither-ms: applies to --cycle confirm or quiet, not to the echo wait");
    }
    check_options(o, *flags);
    if (args->bursts < 1 || args->bursts > 100000) throw UsageError("--bursts: must be in 1..100000");
    if (!(args->duration_s > 0.0 && args->duration_s <= 86400.0))
      throw UsageError("--duration: must be in (0, 86400] s");
    const std::string truth_out = !args->truth_out.empty()
                                      ? args->truth_out
                                      : std::filesystem::path(args->out).replace_extension("").string() + ".truth.csv";
    if (std::filesystem::absolute(truth_out) == std::filesystem::absolute(args->out)) {
      throw UsageError("--truth-out: must differ from the log file");
    }
    const bool path_is_file = args->path.rfind("grid:", 0) != 0 && args->path.rfind("walk:", 0) != 0;
    OutputSet out({args->plan, args->beacons, path_is_file ? args->path : std::string()});
    out.expect_file(args->out).expect_file(truth_out);
    auto plan = load_plan_or_beacons(args->plan, args->beacons);
    apply_model(plan.floorplan.system, args->model);
    const coverage::Scene scene(plan.floorplan);
    verification::Trajectory trajectory;
    const double cycle_s = plan.floorplan.system.min_cycle_ms * 1e-3;
    if (args->path.rfind("grid:", 0) == 0) {
      const double spacing = parse_positive(args->path.substr(5), "--path grid:SPACING", 0.01, 100.0, "m");
      // The stations' grid is counted before it is made; then the bursts it needs.
      const double cells = verification::grid_station_cells(scene, spacing);
      if (cells > geometry::limits::kMaxGridCells) {
        throw UsageError("--path grid:" + geometry::general(spacing) + ": the grid over the house " +
                         geometry::limits::over_limit("cells", cells, geometry::limits::kMaxGridCells));
      }
      trajectory = verification::grid_stations(scene, spacing, args->bursts, o.seed);
      check_bursts(static_cast<double>(trajectory.path.size()) * args->bursts,
                   "--path grid:" + geometry::general(spacing) + " with --bursts " + std::to_string(args->bursts) +
                       " (" + std::to_string(trajectory.path.size()) + " stations)");
    } else if (args->path.rfind("walk:", 0) == 0) {
      const double speed = parse_positive(args->path.substr(5), "--path walk:SPEED", 1e-3, 20.0, "m/s");
      check_bursts(args->duration_s / cycle_s, "--duration " + geometry::general(args->duration_s) + " s");
      trajectory = verification::random_walk(scene, speed, args->duration_s, o.seed);
    } else {
      auto loaded = verification::load_path(args->path);
      if (!loaded.ok()) throw UsageError(loaded.error->str());
      // A robot is on the floor of the house: a point outside every room and doorway, or in
      // a piece of furniture, is a mistake.
      if (const auto off = verification::first_off_floor(scene, *loaded.value)) {
        throw UsageError(args->path + ": line " + std::to_string(off->index + 2) + ": " + off->why);
      }
      trajectory.path = std::move(*loaded.value);
      check_bursts((trajectory.path.back().t_s - trajectory.path.front().t_s) / cycle_s,
                   args->path + ": the path's " +
                       geometry::general(trajectory.path.back().t_s - trajectory.path.front().t_s) + " s");
    }
    if (trajectory.path.empty()) throw UsageError("--path: the house has no navigable point for it");
    // Written as they are made, into the staged files (OutputSet::stream): a failure part of
    // the way, or a refusal, still leaves nothing.
    struct Writer : verification::BurstSink {
      const geometry::PlanFile* plan;
      OutputSet::Stream* truth;
      OutputSet::Stream* log;
      void burst(const verification::PathPoint& at, const std::vector<verification::LogRow>& rows) override {
        verification::append_path_row(at, &truth->buffer());
        truth->written();
        for (const auto& r : rows) verification::append_log_row(r, *plan, &log->buffer());
        log->written();
      }
    } writer;
    writer.plan = &plan;
    writer.truth = &out.stream(truth_out);
    writer.log = &out.stream(args->out);
    writer.truth->write(std::string(verification::kPathHeader) + "\n");
    writer.log->write(std::string(verification::kLogHeader) + "\n");
    const auto simulated = verification::simulate(scene, plan, trajectory, o, writer);
    if (!simulated.ok()) throw UsageError(simulated.error->str());
    const auto& sim = *simulated.value;
    out.commit();
    if (!global.quiet) {
      std::fprintf(stderr, "sappo simulate: %zu bursts, %zu readings over %.1f s; wrote %s and %s\n", sim.bursts,
                   sim.readings, sim.last_t_s - sim.first_t_s, args->out.c_str(), truth_out.c_str());
    }
    return 0;
  };
}

}  // namespace

SAPPO_REGISTER_COMMAND(50, add_simulate_command);

}  // namespace sappo::cli
