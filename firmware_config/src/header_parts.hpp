// What the beacon headers (generate.cpp) and the robot header (robot_header.cpp) both write:
// the provenance, the units, the radio and the battery schedule, so that they always agree.
#pragma once

#include <cstddef>
#include <string>

#include "c_text.hpp"
#include "model.hpp"
#include "sappo/firmware_config/firmware.hpp"
#include "sappo/firmware_config/radio.hpp"
#include "sappo/geometry/plan_file.hpp"

namespace sappo::firmware_config::detail {

struct HeaderContext {
  const geometry::PlanFile& plan;
  const FirmwareOptions& options;
  const FirmwareModel& model;
  std::string label;        // the plan, as the headers name it
  std::string fingerprint;  // of the plan document
};

inline constexpr const char* kUnits =
    " * Units are in the names: _MM millimetres, _UM micrometres, _CDEG hundredths of a degree\n"
    " * counter-clockwise from the floor plan's +x axis, _CDEGC hundredths of a degree Celsius,\n"
    " * _US microseconds, _MS milliseconds. docs/firmware.md describes every field.\n";

// The header comment's lines naming the tool, the plan and its fingerprint.
std::string provenance(const HeaderContext& ctx);

// A pipe address as one integer literal, and as its bytes, least significant first.
std::string address_value(const PipeAddress& a);
std::string address_bytes(const PipeAddress& a);

// The nRF24L01 and 433 MHz sync defines. `zone`: whose channel (a beacon's home zone; the
// robot's first, zone 0).
void add_radio(DefineBlock& d, const HeaderContext& ctx, std::size_t zone = 0);
// The battery beacons' sleep schedule (seed §10.5).
void add_schedule(DefineBlock& d);

// sappo_deployment.h (robot_header.cpp).
std::string robot_header(const HeaderContext& ctx);

}  // namespace sappo::firmware_config::detail
