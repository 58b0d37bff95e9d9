// `sappo simulate PLAN --path PATH.csv -o LOG.csv`: a synthetic time-of-flight log
// (docs/spec.md §11, docs/verify.md).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "flags.hpp"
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
  if (used == 0 || used != text.size() || !(v > 0.0) || !std::isfinite(v))
    throw UsageError(what + ": '" + text + "' is not a positive number");
  if (v < lo || v > hi)
    throw UsageError(what + ": must be in [" + geometry::general(lo) + ", " + geometry::general(hi) + "] " + unit +
                     ", got " + geometry::general(v));
  return v;
}

// Refuses a simulation of about `bursts` bursts past the limit; `what` asked for them.
void check_bursts(double bursts, const std::string& what) {
  if (const std::string problem = verification::bursts_problem(bursts); !problem.empty())
    throw UsageError(what + " " + problem);
}

struct Args {
  std::string model;  // --model: empty keeps the floor plan's
  std::string plan, beacons, path, out, truth_out;
  std::string cycle = "echo";
  bool no_reflections = false, no_geometry = false, noiseless = false;
  verification::SimulationOptions options;  // the flags below write into these
  verification::TrajectoryOptions trajectory;
};

verification::CycleAlgorithm cycle_named(const std::string& name) {
  if (name == "echo") return verification::CycleAlgorithm::echo_wait;
  if (name == "confirm") return verification::CycleAlgorithm::confirmation;
  if (name == "quiet") return verification::CycleAlgorithm::quiet;
  throw UsageError("--cycle: must be echo, confirm or quiet, got '" + name + "'");
}

// What --path names: stations on a grid, a random walk, or a path file, each bounded before it
// is made (or, for a file, simulated).
verification::Trajectory make_trajectory(const Args& args, const coverage::Scene& scene, double cycle_s) {
  const verification::TrajectoryOptions& t = args.trajectory;
  if (args.path.rfind("grid:", 0) == 0) {
    const double spacing =
        parse_positive(args.path.substr(5), "--path grid:SPACING", t.kMinSpacing_m, t.kMaxSpacing_m, "m");
    // The stations' grid is counted before it is made; then the bursts it needs.
    if (const std::string problem = verification::grid_stations_problem(scene, spacing); !problem.empty())
      throw UsageError("--path grid:" + geometry::general(spacing) + ": " + problem);
    auto trajectory = verification::grid_stations(scene, spacing, t.bursts_per_station, args.options.seed);
    check_bursts(static_cast<double>(trajectory.path.size()) * t.bursts_per_station,
                 "--path grid:" + geometry::general(spacing) + " with --bursts " +
                     std::to_string(t.bursts_per_station) + " (" + std::to_string(trajectory.path.size()) +
                     " stations)");
    return trajectory;
  }
  if (args.path.rfind("walk:", 0) == 0) {
    const double speed =
        parse_positive(args.path.substr(5), "--path walk:SPEED", t.kMinSpeed_mps, t.kMaxSpeed_mps, "m/s");
    check_bursts(t.duration_s / cycle_s, "--duration " + geometry::general(t.duration_s) + " s");
    return verification::random_walk(scene, speed, t.duration_s, args.options.seed);
  }
  auto loaded = verification::load_path(args.path);
  if (!loaded.ok()) throw UsageError(loaded.error->str());
  // A robot is on the floor of the house: a point outside every room and doorway, or in a
  // piece of furniture, is a mistake.
  if (const auto off = verification::first_off_floor(scene, *loaded.value))
    throw UsageError(args.path + ": line " + std::to_string(off->index + 2) + ": " + off->why);
  verification::Trajectory trajectory;
  trajectory.path = std::move(*loaded.value);
  const double span_s = trajectory.path.back().t_s - trajectory.path.front().t_s;
  check_bursts(span_s / cycle_s, args.path + ": the path's " + geometry::general(span_s) + " s");
  return trajectory;
}

// The bursts as they are made, into the staged files (OutputSet::stream): a failure part of
// the way, or a refusal, still leaves nothing.
struct Writer : verification::BurstSink {
  const geometry::PlanFile* plan = nullptr;
  OutputSet::Stream *truth = nullptr, *log = nullptr;
  void burst(const verification::PathPoint& at, const std::vector<verification::LogRow>& rows) override {
    verification::append_path_row(at, &truth->buffer());
    truth->written();
    for (const auto& r : rows) verification::append_log_row(r, *plan, &log->buffer());
    log->written();
  }
};

Runner add_simulate_command(CLI::App& app, const GlobalOptions& global) {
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
  flags->add("--bursts", args->trajectory.bursts_per_station, "bursts_per_station", "bursts per grid station");
  flags->add("--duration", args->trajectory.duration_s, "duration_s", "seconds of random walk");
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
    for (const CLI::Option* effect : effects) {
      if (args->noiseless && effect->count() > 0)
        throw UsageError("--noiseless: turns every effect off, so " + effect->get_name() +
                         " would be ignored; give one or the other");
    }
    verification::SimulationOptions o = args->options;
    o.reflections = !args->no_reflections;
    o.transducer_geometry = !args->no_geometry;
    if (args->noiseless) o = o.without_effects();
    o.cycle = cycle_named(args->cycle);
    if (o.cycle == verification::CycleAlgorithm::echo_wait && dither->count() > 0 && o.dither_ms != 0.0)
      throw UsageError("--dither-ms: applies to --cycle confirm or quiet, not to the echo wait");
    check_options(o, *flags);
    check_options(args->trajectory, *flags);
    const std::string truth_out = !args->truth_out.empty()
                                      ? args->truth_out
                                      : std::filesystem::path(args->out).replace_extension("").string() + ".truth.csv";
    if (std::filesystem::absolute(truth_out) == std::filesystem::absolute(args->out))
      throw UsageError("--truth-out: must differ from the log file");
    const bool path_is_file = args->path.rfind("grid:", 0) != 0 && args->path.rfind("walk:", 0) != 0;
    OutputSet out({args->plan, args->beacons, path_is_file ? args->path : std::string()});
    out.expect_file(args->out).expect_file(truth_out);
    auto plan = load_plan_or_beacons(args->plan, args->beacons);
    apply_model(plan.floorplan.system, args->model);
    const coverage::Scene scene(plan.floorplan);
    const auto trajectory = make_trajectory(*args, scene, plan.floorplan.system.min_cycle_ms * 1e-3);
    if (trajectory.path.empty()) throw UsageError("--path: the house has no navigable point for it");
    Writer writer;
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
