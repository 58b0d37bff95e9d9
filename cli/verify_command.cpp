// `sappo verify PLAN --log LOG.csv [--truth PATH.csv]`: the log replayed through the robot's
// localization core, positions and error statistics (docs/spec.md §11, docs/verify.md); with
// the truth, and the render stage built, the track map and the error's CDF (docs/render.md).
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "flags.hpp"
#include "sappo/firmware_config/deployment.hpp"
#include "sappo/verification/verify.hpp"
#include "sappo/render/verify_maps.hpp"

namespace sappo::cli {
namespace {

// Where verify writes without -o: a folder beside the log, named after it (walk.csv:
// walk.verify/), never the current directory.
std::string default_out_dir(const std::string& log) {
  std::filesystem::path p(log);
  return (p.parent_path() / (p.stem().string() + ".verify")).string();
}

// Pictures of a long log are drawn from a sample of its cycles (every k-th, k doubling as the
// log goes on): memory for the picture, not the log. The statistics count every cycle.
constexpr std::size_t kMaxPictureCycles = std::size_t{1} << 18;

struct TrackSample {
  std::vector<render::TrackPoint> points;
  std::size_t stride = 1, seen = 0;
  void add(const render::TrackPoint& p) {
    if (seen++ % stride != 0) return;
    points.push_back(p);
    if (points.size() < kMaxPictureCycles) return;
    std::size_t kept = 0;
    for (std::size_t i = 0; i < points.size(); i += 2) points[kept++] = points[i];
    points.resize(kept);
    stride *= 2;
  }
};

// The replay's fixes as it goes: into the staged positions.csv (OutputSet::Stream) and, with a
// truth, the track map's sample.
struct Recorder : verification::FixSink {
  OutputSet::Stream* positions = nullptr;
  TrackSample* sample = nullptr;  // null without a truth
  void fix(const verification::FixRecord& fix, const verification::Evaluator::Compared& compared) override {
    verification::append_position_row(fix, compared, &positions->buffer());
    positions->written();
    if (sample) {
      sample->add({fix.t_s, fix.x, fix.y, fix.usable(), compared.error, compared.truth_x, compared.truth_y,
                   compared.localizable != 0, fix.settled});
    }
  }
};

using NamedFiles = std::vector<std::pair<std::string, std::string>>;

// The track map and the error's CDF of a replay against the truth, with their sidecars.
NamedFiles draw_maps(const coverage::Scene& scene, const geometry::PlanFile& plan,
                     const verification::StreamedVerification& r, const TrackSample& sample,
                     render::VerifyMapOptions options) {
  options.log_cycles = sample.stride > 1 ? r.verification.cycles : 0;
  const auto maps = render::render_verify_maps(scene, plan.beacons, *r.exact, *r.grid, sample.points, options);
  if (!maps.ok()) {
    if (maps.failure == render::RenderedMap::Failure::backend) throw std::runtime_error(maps.error);
    throw UsageError(maps.error);
  }
  NamedFiles files;
  for (auto& [name, bytes] : maps.named_bytes()) files.emplace_back(name, std::move(bytes));
  return files;
}

// What the summary line names: the pictures, not their sidecars, are what a person opens.
std::string written_names(const std::string& out_dir, const NamedFiles& files) {
  std::string names = out_dir + "/positions.csv";
  for (const auto& [name, bytes] : files) {
    if (name.size() > 5 && name.compare(name.size() - 5, 5, ".json") == 0) continue;
    names += ", " + out_dir + "/" + name;
  }
  return names;
}

Runner add_verify_command(CLI::App& app, const GlobalOptions& global) {
  struct Args {
    std::string model;  // --model: empty keeps the floor plan's
    std::string plan;
    std::string beacons;
    std::string log;
    std::string truth;
    std::string out;
    std::string filter = firmware_config::filter_name(verification::VerifyOptions{}.filter);
    bool json = false;
    verification::VerifyOptions options;  // the flags below write into it
    render::VerifyMapOptions maps;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd =
      app.add_subcommand("verify",
                         "Replay a time-of-flight log through the robot's localization core; write positions.csv "
                         "and, with the truth, print the error statistics.");
  add_plan_or_beacons(cmd, &args->plan, &args->beacons);
  auto flags = std::make_shared<BoundFlags>(cmd);
  cmd->add_option("--log", args->log, "LOG.csv (cycle,t_s,robot,beacon,tof_us,temperature_c)")->required();
  cmd->add_option("--truth", args->truth, "PATH.csv (t_s,x,y,heading_deg): where the robot really was");
  cmd->add_option("-o,--out", args->out,
                  "directory for positions.csv and, with --truth, track.png and error_cdf.png "
                  "(default: LOG.verify/ beside the log)");
  cmd->add_option("--filter", args->filter,
                  "a range filter per beacon, none, ma (moving average), median, ema, kalman (seed §13) or track (the "
                  "gate's alpha-beta tracker), or motion (a constant-velocity Kalman filter of the robot's position)")
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "print the statistics as JSON");
  verification::VerifyOptions& o = args->options;
  flags->add("--zone-beacons", o.zone_max_beacons, "zone_max_beacons",
             "a house of radio zones: the most beacons a zone's table holds, as sappo firmware --zone-beacons made "
             "the robot's header (2..254)");
  flags->add("--max-speed", o.max_speed_mps, "max_speed_mps", "the robot's top speed, m/s, for gating");
  flags->add("--window", o.window, "window", "moving-average window, readings");
  flags->add("--ema-alpha", o.ema_alpha, "ema_alpha", "EMA smoothing factor in (0, 1]");
  flags->add("--kalman-q", o.kalman_q_m2, "kalman_q_m2", "Kalman process variance per reading, m²");
  flags->add("--track-alpha", o.track_alpha, "track_alpha", "range tracker's gain on the range, (0, 1]");
  flags->add("--track-beta", o.track_beta, "track_beta", "range tracker's gain on the rate, [0, 1]");
  flags->add("--motion-q", o.motion_accel_psd, "motion_accel_psd",
             "motion filter: the robot's acceleration noise density, m²/s³");
  flags->add("--motion-max-sigma", o.motion_max_sigma_m, "motion_max_sigma_m",
             "motion filter: " + firmware_config::motion_max_sigma_rule());
  flags->add("--motion-late-share", o.motion_late_share, "motion_late_share",
             "motion filter: " + firmware_config::motion_late_share_rule());
  flags->add("--font-dir", args->maps.font_dir, "font_dir",
             "directory with DejaVuSans.ttf and DejaVuSans-Bold.ttf, for the pictures");
  add_model_flag(cmd, args->model);
  return [cmd, args, flags, &global]() -> int {
    if (!cmd->parsed()) return -1;
    verification::VerifyOptions options = args->options;
    const auto filter = firmware_config::filter_from_name(args->filter);
    if (!filter)
      throw UsageError(std::string("--filter: must be ") + firmware_config::kFilterNames + ", got '" + args->filter +
                       "'");
    options.filter = *filter;
    check_options(options, *flags);
    const render::VerifyMapOptions& map_options = args->maps;
    check_options(map_options, *flags);
    const std::string out_dir = args->out.empty() ? default_out_dir(args->log) : args->out;
    // The pictures' names are known here so that a truth file called v/track.json is refused
    // before the work; commit() checks every name again.
    OutputSet out({args->plan, args->beacons, args->log, args->truth});
    out.expect_dir(out_dir).expect_file(out_dir + "/positions.csv");
    if (!args->truth.empty()) {
      for (const char* name : {"track.png", "track.json", "error_cdf.png", "error_cdf.json"})
        out.expect_file(out_dir + "/" + name);
    }
    auto plan = load_plan_or_beacons(args->plan, args->beacons);
    apply_model(plan.floorplan.system, args->model);
    const verification::VerifyInputs inputs{args->log, args->truth};
    // The localizable map against the truth: its grid is counted before it is made.
    if (!inputs.truth.empty()) check_grid_cells(plan.floorplan, verification::kTruthGridCell_m, args->plan);
    const coverage::Scene scene(plan.floorplan);
    // Read, replayed and written cycle by cycle: memory follows the house and the robots,
    // not the log. A bad row found late still leaves nothing (the outputs are staged).
    TrackSample sample;
    Recorder recorder;
    recorder.positions = &out.stream(out_dir + "/positions.csv");
    recorder.positions->write(std::string(verification::kPositionsHeader) + "\n");
    if (!inputs.truth.empty()) recorder.sample = &sample;
    auto run = verification::verify_stream(plan, scene, inputs, options, recorder);
    if (!run.ok()) throw UsageError(run.error->str());
    const verification::StreamedVerification& r = *run.value;
    const std::string warning = verification::truth_span_warning(r, inputs);
    if (!warning.empty() && !global.quiet) std::cerr << "sappo verify: warning: " << warning << "\n";
    const verification::Verification& v = r.verification;
    // The pictures go in the same atomic write: a failure to draw leaves nothing behind.
    const auto files = r.grid ? draw_maps(scene, plan, r, sample, map_options) : NamedFiles{};
    out.add_in(out_dir, files);
    out.commit();
    std::cout << (args->json ? verification::verification_json(v) : verification::verification_text(v, args->filter));
    if (args->json && v.echo_overlap() && !global.quiet)
      std::cerr << "sappo verify: " << verification::echo_overlap_warning(v) << "\n";
    if (!global.quiet && !args->json) {
      std::cerr << "sappo verify: wrote " << written_names(out_dir, files) << "\n";
    }
    return 0;
  };
}

}  // namespace

SAPPO_REGISTER_COMMAND(60, add_verify_command);

}  // namespace sappo::cli
