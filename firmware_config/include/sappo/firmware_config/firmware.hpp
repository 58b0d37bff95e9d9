// Firmware configuration (SPEC §10): from a plan to the headers that go onto the beacons'
// ATmega328 and into the robot's firmware, plus the localization core they run with.
//
// generate_firmware() returns the files to write, or one Diagnostic naming the file, the plan
// path and the rule when the plan does not fit the headers (more beacons than the one-byte id
// space, a coordinate beyond the int32 millimetre range, ...). It writes nothing itself:
// `sappo firmware` and `sappo plan` hand the files to cli::write_outputs. Output is a pure
// function of the plan and the options (no dates), so regenerating changes nothing.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sappo/core/localizer.hpp"
#include "sappo/geometry/io.hpp"
#include "sappo/geometry/plan_file.hpp"

namespace sappo::firmware_config {

// Radio ids are one byte: 0 is the robot, 255 a broadcast, so 254 beacons per radio zone. A
// house with more is split into zones, each on its own channel with its own ids
// (docs/firmware.md §4.1).
inline constexpr int kMaxBeacons = 254;
// Room indices are one byte, 255 meaning none.
inline constexpr int kMaxRooms = 255;
// Vertex indices in the robot header are 16-bit.
inline constexpr int kMaxVertices = 65535;

// The version of this library, "0.1.0".
const char* default_tool_version();

struct FirmwareOptions {
  std::string tool_version = default_tool_version();  // who made the headers
  // How the headers name the plan they came from; empty: the plan's source file.
  std::string plan_label;
  // The seed of the house's radio identity (nRF24L01 channel, pipe addresses, 433 MHz house
  // code); empty: the floor plan's name. Give two neighbouring houses different keys.
  std::string radio_key;
  // nRF24L01 channel 0..125 instead of the derived one (74..81).
  std::optional<int> nrf_channel;
  // The most beacons a radio zone's table may hold (its own and the guests that hear its
  // floor), 2..kMaxBeacons. A house with no more beacons than this is one zone, on one channel.
  int zone_max_beacons = kMaxBeacons;
  // Coldest air the time-of-flight timeout must allow for, °C (sound is slowest then).
  double coldest_c = -10.0;
  // Added to the longest flight for the timeout, as a fraction of it.
  double timeout_margin = 0.10;
  // The filter the robot's Localizer runs (sappo_deployment::options(), SAPPO_FILTER).
  core::RangeFilter filter = core::RangeFilter::kNone;
  // With the motion filter: a fix whose own 1σ exceeds this many metres (or whose
  // prediction's exceeded 1.5 times it) is kUncertain; 0: never (as sappo verify
  // --motion-max-sigma). SAPPO_MOTION_MAX_SIGMA_UM. The default is the core's.
  double motion_max_sigma_m = core::LocalizerOptions<double>{}.motion_max_sigma_m;
  // With the motion filter: the share of readings taken to be late detections (as sappo
  // verify --motion-late-share). SAPPO_MOTION_LATE_SHARE_PPM. The default is the core's.
  double motion_late_share = core::LocalizerOptions<double>{}.motion_late_share;
  // When the robot bursts next (sappo_deployment::next_burst_delay_s, SAPPO_QUIET_CYCLE).
  enum class Cycle {
    echo,   // SAPPO_MIN_CYCLE_MS after each burst (the seed's echo wait)
    quiet,  // as soon as no wall bounce of the last bursts can beat a direct path
  };
  Cycle cycle = Cycle::echo;

  bool IsValid(geometry::FieldError* error) const;
};

// The longest slant a beacon hears by the plan's hearing model: its range_m under the sector,
// its R0 under the beam (SPEC §14: beyond the on-axis range no margin is left).
double hearing_reach_m(const geometry::Beacon& beacon, const geometry::SystemParams& system);

// How long a beacon listens for a burst after the sync pulse (SAPPO_TOF_TIMEOUT_US, µs): its
// whole reach (hearing_reach_m) at the coldest air the options allow for, plus their margin,
// plus a late sync detection (latency_us, when positive). The simulator drops longer flights
// by it too.
double tof_timeout_us(double range_m, double latency_us, const FirmwareOptions& options);

// (path relative to the output directory, text): beacon_<id>.h in plan order,
// sappo_deployment.h, then sappo/core/*.hpp.
using FirmwareFiles = std::vector<std::pair<std::string, std::string>>;

// The files, or the rule the plan breaks (then nothing may be written); warnings either way.
geometry::Result<FirmwareFiles> generate_firmware(const geometry::PlanFile& plan,
                                                  const FirmwareOptions& options = FirmwareOptions());

// The core's headers as embedded in the tool: (path such as "sappo/core/localizer.hpp", text).
FirmwareFiles core_header_files();

}  // namespace sappo::firmware_config
