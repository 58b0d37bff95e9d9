// `sappo verify PLAN --log LOG.csv [--truth PATH.csv]`: the log replayed through the robot's
// localization core, positions and error statistics (docs/spec.md §11, docs/verify.md).
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "sappo/firmware_config/verify.hpp"

namespace sappo::cli {
namespace {

Runner add_verify_command(CLI::App& app, const GlobalOptions& global) {
  struct Args {
    std::string plan;
    std::string log;
    std::string truth;
    std::string out = ".";
    std::string filter = "none";
    bool json = false;
    std::optional<double> max_speed;
    std::optional<int> window;
    std::optional<double> ema_alpha;
    std::optional<double> kalman_q;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "verify",
      "Replay a time-of-flight log through the robot's localization core; write positions.csv "
      "and, with the truth, print the error statistics.");
  cmd->add_option("PLAN", args->plan, "sappo-plan v1 file (plan.json)")->required();
  cmd->add_option("--log", args->log, "LOG.csv (cycle,t_s,robot,beacon,tof_us,temperature_c)")->required();
  cmd->add_option("--truth", args->truth, "PATH.csv (t_s,x,y,heading_deg): where the robot really was");
  cmd->add_option("-o,--out", args->out, "directory for positions.csv")->capture_default_str();
  cmd->add_option("--filter", args->filter, "range filter per beacon: none, ma (moving average), ema, kalman (seed §13), median")
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "print the statistics as JSON");
  cmd->add_option("--max-speed", args->max_speed, "the robot's top speed, m/s, for gating (default 1)");
  cmd->add_option("--window", args->window, "moving-average window, readings (default 4)");
  cmd->add_option("--ema-alpha", args->ema_alpha, "EMA smoothing factor in (0, 1] (default 0.5)");
  cmd->add_option("--kalman-q", args->kalman_q, "Kalman process variance per reading, m² (default 1e-4)");
  return [cmd, args, &global]() -> int {
    if (!cmd->parsed()) return -1;
    firmware_config::VerifyOptions options;
    if (args->filter == "none") options.filter = core::RangeFilter::kNone;
    else if (args->filter == "ma") options.filter = core::RangeFilter::kMovingAverage;
    else if (args->filter == "ema") options.filter = core::RangeFilter::kEma;
    else if (args->filter == "kalman") options.filter = core::RangeFilter::kKalman;
    else if (args->filter == "median") options.filter = core::RangeFilter::kMedian;
    else throw UsageError("--filter: must be none, ma, ema, kalman or median, got '" + args->filter + "'");
    options.max_speed_mps = args->max_speed;
    options.window = args->window;
    options.ema_alpha = args->ema_alpha;
    options.kalman_q_m2 = args->kalman_q;
    std::string error;
    if (!options.IsValid(&error)) {
      const std::string field = error.substr(0, error.find(':'));
      const std::string flag = field == "max_speed_mps" ? "--max-speed" : field == "kalman_q_m2" ? "--kalman-q"
                               : field == "ema_alpha" ? "--ema-alpha" : "--window";
      throw UsageError(flag + error.substr(error.find(':')));
    }
    const auto plan = load_plan_file(args->plan);
    auto log = firmware_config::load_log(args->log, plan);
    if (!log.ok()) throw UsageError(log.error->str());
    std::optional<std::vector<firmware_config::PathPoint>> truth;
    if (!args->truth.empty()) {
      auto loaded = firmware_config::load_path(args->truth);
      if (!loaded.ok()) throw UsageError(loaded.error->str());
      truth = std::move(*loaded.value);
    }
    check_output_dir(args->out);
    const coverage::Scene scene(plan.floorplan);
    const auto exact = coverage::exact_coverage(scene, plan.beacons);
    const auto grid = coverage::coverage_grid(scene, plan.beacons, exact.beacon_regions, 0.02);
    const auto fixes = firmware_config::replay(plan, *log.value, options);
    const auto v = firmware_config::evaluate_fixes(plan, scene, grid, fixes, truth ? &*truth : nullptr);
    write_outputs(args->out, {{"positions.csv", firmware_config::positions_csv(fixes, v)}});
    std::cout << (args->json ? firmware_config::verification_json(v)
                             : firmware_config::verification_text(v, args->filter));
    if (!global.quiet && !args->json) std::cerr << "sappo verify: wrote " << args->out << "/positions.csv\n";
    return 0;
  };
}

}  // namespace

SAPPO_REGISTER_COMMAND(60, add_verify_command);

}  // namespace sappo::cli
