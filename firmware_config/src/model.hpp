// What the headers say, as integers: the plan checked against the headers' integer types and
// converted once, so that the beacon headers, the robot header and the tool's own Deployment
// all carry the same numbers.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "sappo/firmware_config/firmware.hpp"
#include "sappo/firmware_config/radio.hpp"

namespace sappo::firmware_config::detail {

struct BeaconModel {
  std::uint8_t id = 0;         // plan index + 1
  std::string name;            // the plan's id
  std::string file;            // beacon_<name>.h
  std::uint8_t room = 0;
  std::int32_t x_mm = 0;
  std::int32_t y_mm = 0;
  std::int16_t z_mm = 0;
  std::uint16_t yaw_cdeg = 0;  // 0..35999
  std::uint16_t arc_cdeg = 0;
  std::int16_t tilt_cdeg = 0;
  std::uint16_t cone_cdeg = 0;
  std::uint8_t transducers = 0;
  std::vector<std::uint16_t> axis_cdeg;  // each transducer's axis, floor plan frame
  std::string transducer;      // "hc-sr04", ...
  std::uint32_t range_mm = 0;
  std::uint32_t tof_timeout_us = 0;
  std::int32_t latency_us = 0;
  bool battery = false;
  PipeAddress address{};
};

struct RoomModel {
  std::string id;
  std::string name;
  std::vector<std::int32_t> vertices_mm;  // x0, y0, x1, y1, ...
  std::vector<std::uint8_t> wake_ids;     // battery beacons mounted in the room
  std::vector<std::uint8_t> neighbours;   // rooms reached through an open opening
};

// Where sound crosses a room's boundary: an open opening's segment (and, through a thick wall,
// its passage's far side), x0, y0, x1, y1.
struct OpeningModel {
  std::string id;
  std::int32_t mm[4] = {0, 0, 0, 0};
};

// Furniture that can block a ray between a beacon and the robot (taller than the lower end).
struct ObstacleModel {
  std::string name;
  std::uint8_t room = 0;
  std::uint16_t height_mm = 0;
  std::uint16_t base_mm = 0;  // above the floor: hangs (a cabinet, a lamp)
  std::vector<std::int32_t> vertices_mm;  // x0, y0, x1, y1, ...
};

struct FirmwareModel {
  std::vector<BeaconModel> beacons;
  std::vector<RoomModel> rooms;
  std::vector<OpeningModel> openings;
  std::vector<ObstacleModel> obstacles;
  std::uint32_t robot_radius_mm = 0;
  std::uint16_t emitter_cone_cdeg = 3000;
  std::int16_t emitter_tilt_cdeg = 0;
  RadioPlan radio;
  std::uint8_t ring_sides = 0;
  std::uint32_t ring_side_um = 0;
  std::uint32_t ring_gap_um = 0;
  std::uint8_t receiver_faces = 16;  // one face per 22.5° transducer
  std::uint32_t receiver_side_um = 0;
  std::int16_t emitter_z_mm = 0;
  std::uint32_t sigma_tof_ns = 0;
  std::uint32_t hdop_max_milli = 0;  // fixes with a higher HDOP are not localizable (SPEC §3)
  std::int16_t temperature_cdegc = 0;
  std::int16_t humidity_permille = -1;  // -1: not given
  std::uint16_t min_cycle_ms = 0;
  double coldest_c = -10.0;
  double coldest_speed_mps = 0.0;
  double timeout_margin = 0.1;
};

// Checks the plan against the headers' integer types and converts it; the error names the
// plan's file and path. Warnings (precision, radio overlaps) are appended.
std::variant<FirmwareModel, geometry::Diagnostic> build_model(
    const geometry::PlanFile& plan, const FirmwareOptions& options,
    std::vector<geometry::Diagnostic>* warnings);

}  // namespace sappo::firmware_config::detail
