// `sappo firmware PLAN -o DIR`: the beacons' and the robot's configuration headers and the
// localization core (SPEC §10, docs/firmware.md).
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "flags.hpp"
#include "sappo/firmware_config/deployment.hpp"
#include "sappo/firmware_config/firmware.hpp"
#include "sappo/geometry/plan_file.hpp"

namespace sappo::cli {

namespace {

Runner add_firmware_command(CLI::App& app, const GlobalOptions& global) {
  struct Args {
    std::string model;  // --model: empty keeps the floor plan's
    std::string plan;
    std::string beacons;
    std::string out_dir;
    std::string filter = firmware_config::filter_name(firmware_config::FirmwareOptions{}.filter);
    std::string cycle = "echo";
    firmware_config::FirmwareOptions options;  // the flags below write into it
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd =
      app.add_subcommand("firmware",
                         "Configuration headers for every beacon (beacon_<id>.h, ATmega328) and for the robot "
                         "(sappo_deployment.h), plus the localization core (sappo/core/*.hpp) they run with.");
  add_plan_or_beacons(cmd, &args->plan, &args->beacons);
  auto flags = std::make_shared<BoundFlags>(cmd);
  cmd->add_option("-o,--out", args->out_dir, "output directory (created if missing)")->required();
  cmd->add_option("--channel", args->options.nrf_channel,
                  "nRF24L01 channel 0..125 instead of the one derived from the house (74..81)");
  flags->name("nrf_channel", "--channel");
  cmd->add_option("--radio-key", args->options.radio_key,
                  "seed of the house's radio channel and addresses (default: the floor plan's "
                  "name); give neighbouring houses different keys");
  flags->add("--zone-beacons", args->options.zone_max_beacons, "zone_max_beacons",
             "most beacons in a radio zone's table, 2..254: a house with more is split into zones of "
             "whole rooms, each on its own channel with its own ids (docs/firmware.md §4.1)");
  flags->add("--coldest", args->options.coldest_c, "coldest_c",
             "coldest air temperature the time-of-flight timeout allows for, °C");
  cmd->add_option("--filter", args->filter,
                  std::string("the filter the robot's localizer runs: ") + firmware_config::kFilterNames +
                      " (as sappo verify --filter)")
      ->capture_default_str();
  flags->add(
      "--motion-max-sigma", args->options.motion_max_sigma_m, "motion_max_sigma_m",
      "with --filter motion: " + firmware_config::motion_max_sigma_rule() + ", as sappo verify --motion-max-sigma");
  flags->add(
      "--motion-late-share", args->options.motion_late_share, "motion_late_share",
      "with --filter motion: " + firmware_config::motion_late_share_rule() + ", as sappo verify --motion-late-share");
  cmd->add_option("--cycle", args->cycle,
                  "when the robot bursts next (sappo_deployment::next_burst_delay_s): echo, "
                  "SAPPO_MIN_CYCLE_MS after each burst (the seed's echo wait); quiet, as soon as no "
                  "wall bounce can beat a direct path (as sappo simulate --cycle quiet)")
      ->capture_default_str();
  add_model_flag(cmd, args->model);
  return [cmd, args, flags, &global]() -> int {
    if (!cmd->parsed()) return -1;
    firmware_config::FirmwareOptions options = args->options;
    const auto filter = firmware_config::filter_from_name(args->filter);
    if (!filter) {
      throw UsageError(std::string("--filter: must be ") + firmware_config::kFilterNames + ", got '" + args->filter +
                       "'");
    }
    options.filter = *filter;
    if (args->cycle == "echo") {
      options.cycle = firmware_config::FirmwareOptions::Cycle::echo;
    } else if (args->cycle == "quiet") {
      options.cycle = firmware_config::FirmwareOptions::Cycle::quiet;
    } else {
      throw UsageError("--cycle: must be echo or quiet, got '" + args->cycle + "'");
    }
    check_options(options, *flags);

    OutputSet out({args->plan, args->beacons});
    out.expect_dir(args->out_dir);
    geometry::PlanFile plan = load_plan_or_beacons(args->plan, args->beacons);
    apply_model(plan.floorplan.system, args->model);
    if (!args->beacons.empty()) options.plan_label = args->plan + " + " + args->beacons;
    const auto output = firmware_config::generate_firmware(plan, options);
    for (const auto& w : output.warnings) std::cerr << "sappo: warning: " << w.str() << "\n";
    if (!output.ok()) {
      geometry::Diagnostic refusal = *output.error;
      if (!args->beacons.empty()) {
        // Point at the input file the rule is about, with its own path.
        if (refusal.path.rfind("beacons", 0) == 0) {
          refusal.file = args->beacons;
        } else if (refusal.path.rfind("floorplan.", 0) == 0) {
          refusal.file = args->plan;
          refusal.path.erase(0, std::string("floorplan.").size());
        }
      }
      throw UsageError(refusal.str());
    }
    out.add_in(args->out_dir, *output.value);
    out.commit();
    if (!global.quiet) {
      std::string zones;
      if (plan.beacons.size() > static_cast<std::size_t>(options.zone_max_beacons)) {
        const auto radio = firmware_config::radio_zones(plan, options);
        if (radio.ok()) {
          zones = " in " + std::to_string(radio.value->size()) + " radio zones (channels";
          for (const auto& z : *radio.value) zones += " " + std::to_string(z.channel);
          zones += ")";
        }
      }
      std::cout << "sappo firmware: wrote " << plan.beacons.size() << " beacon headers" << zones
                << ", sappo_deployment.h and " << firmware_config::core_header_files().size()
                << " core headers (sappo/core/) to " << args->out_dir << "\n";
    }
    return 0;
  };
}

}  // namespace

SAPPO_REGISTER_COMMAND(40, add_firmware_command);

}  // namespace sappo::cli
