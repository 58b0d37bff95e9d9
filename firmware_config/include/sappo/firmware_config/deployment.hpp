// The localization core's Deployment made from a plan, for the tool's own use of the core
// (`sappo verify` replays logs through it). Values go through the very integers the headers
// carry (millimetres, hundredths of a degree), so the tool sees what the robot sees.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sappo/core/deployment.hpp"
#include "sappo/core/localizer.hpp"
#include "sappo/firmware_config/firmware.hpp"
#include "sappo/geometry/io.hpp"
#include "sappo/geometry/plan_file.hpp"

namespace sappo::firmware_config {

// Room for any plan the headers accept.
using HostLimits = core::Limits<254, 255, 16384, 254, 16, 1024, 1024, 16384>;
using HostDeployment = core::Deployment<double, HostLimits>;
using HostLocalizer = core::Localizer<double, HostLimits>;
using HostFix = core::Fix<double, HostLimits>;
// The same in float, as the robot computes: for comparing the robot's arithmetic with the host's.
using RobotDeployment = core::Deployment<float, HostLimits>;

// Fills *out (large: allocate it, e.g. std::make_unique<HostDeployment>()) with the plan's
// beacons in plan order (index i is plan.beacons[i], radio id i + 1), its rooms in floor plan
// order, the ring and receiver geometry and the emitter height. Returns the first rule the
// plan breaks, as generate_firmware() would. A house of several radio zones (more than 254
// beacons) is refused here: its beacons have no one id space (build_zone_deployment).
// Defined for HostDeployment and RobotDeployment.
template <class T>
std::optional<geometry::Diagnostic> build_deployment(const geometry::PlanFile& plan,
                                                     core::Deployment<T, HostLimits>* out);

// A radio zone as the headers have it (docs/firmware.md §4.1): its channel, its rooms (floor
// plan indices) and its members (plan indices of beacons; member k has radio id k + 1 on its
// channel), the first `home` of them mounted in its rooms, the others guests that hear its
// floor. A house of at most FirmwareOptions::zone_max_beacons beacons is one zone of all.
struct RadioZone {
  int channel = 0;
  std::vector<int> rooms;
  std::vector<int> members;
  int home = 0;
};

// The plan's zones, as generate_firmware() writes them with these options, or the rule the
// plan breaks.
geometry::Result<std::vector<RadioZone>> radio_zones(const geometry::PlanFile& plan,
                                                     const FirmwareOptions& options = FirmwareOptions());

// Fills *out with zone `zone`'s table, as the robot's sappo_deployment::load_zone() does:
// every room, and the zone's members, index k with radio id k + 1. Defined for HostDeployment
// and RobotDeployment.
template <class T>
std::optional<geometry::Diagnostic> build_zone_deployment(const geometry::PlanFile& plan,
                                                          const FirmwareOptions& options, int zone,
                                                          core::Deployment<T, HostLimits>* out);
// Every zone's, zone z in (*out)[z] (the zones worked out once).
std::optional<geometry::Diagnostic> build_zone_deployments(const geometry::PlanFile& plan,
                                                           const FirmwareOptions& options,
                                                           std::vector<std::unique_ptr<HostDeployment>>* out);

// Options matching the plan: sigma_range_m = c(temperature_c)·sigma_tof_us, its humidity.
core::LocalizerOptions<double> localizer_options(const geometry::PlanFile& plan);

// The core's filters by the names the command line uses: none, ma, median, ema, kalman,
// track, motion. kFilterNames lists them for messages ("none, ma, ... or motion").
std::optional<core::RangeFilter> filter_from_name(const std::string& name);
const char* filter_name(core::RangeFilter filter);
extern const char* const kFilterNames;

// Whether m is a limit `--motion-max-sigma` (sappo verify and sappo firmware alike) takes:
// [0, 1] metres (0: no fix withheld).
bool motion_max_sigma_in_range(double m);
// What `--motion-max-sigma` does, for both commands' help, from the core's own default and
// ratio: "a fix whose own 1σ exceeds this many metres, or whose prediction's exceeded 1.5
// times it, is 'uncertain', not usable; 0: never (default 0.0115)".
std::string motion_max_sigma_rule();

// Whether s is a share `--motion-late-share` (sappo verify and sappo firmware alike) takes:
// [0, 0.5] (0: the motion filter takes every range for noise).
bool motion_late_share_in_range(double s);
// What `--motion-late-share` does, for both commands' help, with the core's default.
std::string motion_late_share_rule();

}  // namespace sappo::firmware_config
