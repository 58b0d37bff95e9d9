// What the headers say, as integers: the plan checked against the headers' integer types and
// converted once, so that the beacon headers, the robot header and the tool's own Deployment
// all carry the same numbers.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "sappo/firmware_config/firmware.hpp"
#include "sappo/firmware_config/radio.hpp"
#include "sappo/geometry/result.hpp"

namespace sappo::firmware_config::detail {

struct BeaconModel {
  std::uint8_t id = 0;    // radio id in its zone: plan index + 1 in a one-zone house
  std::uint8_t zone = 0;  // its home zone: the zone of the room it is mounted in
  std::string name;       // the plan's id
  std::string file;       // beacon_<name>.h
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
  std::string transducer;                // "hc-sr04", ...
  std::uint32_t range_mm = 0;
  std::uint32_t beam_r0_um = 0;  // beam model: on-axis range R0 (given or calibrated, SPEC §14)
  double reach_m = 0.0;          // the longest slant it hears by the plan's model (the timeout's)
  std::uint32_t tof_timeout_us = 0;
  std::int32_t latency_us = 0;
  bool battery = false;
  PipeAddress address{};
  // The zones it also reports to, beside its home zone (it hears some of their floor), and its
  // radio id in each: (zone, id). Empty in a one-zone house.
  std::vector<std::pair<std::uint8_t, std::uint8_t>> guest_of;
};

struct RoomModel {
  std::string id;
  std::string name;
  std::vector<std::int32_t> vertices_mm;  // x0, y0, x1, y1, ...
  std::vector<std::uint8_t> wake_ids;     // battery beacons serving the room (radio ids in its zone)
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
  std::uint16_t base_mm = 0;              // above the floor: hangs (a cabinet, a lamp)
  std::vector<std::int32_t> vertices_mm;  // x0, y0, x1, y1, ...
};

// A radio zone (docs/firmware.md §4.1): a group of adjacent rooms on its own nRF24L01 channel
// with its own id space. Its members are the beacons mounted in its rooms (home) and those of
// other zones that hear some of its floor (guests); member k has radio id k + 1 in it.
struct ZoneModel {
  int channel = 0;
  std::vector<std::uint8_t> rooms;        // the floor it covers, in floor plan order
  std::vector<std::uint16_t> members;     // plan indices: home ones in plan order, then guests
  std::size_t home = 0;                   // members[0..home) are mounted in its rooms
  std::int32_t box_mm[4] = {0, 0, 0, 0};  // its rooms' bounding box: min x, min y, max x, max y
};

struct FirmwareModel {
  std::vector<BeaconModel> beacons;
  std::vector<RoomModel> rooms;
  std::vector<OpeningModel> openings;
  std::vector<ObstacleModel> obstacles;
  std::uint32_t robot_radius_mm = 0;
  std::uint16_t emitter_cone_cdeg = 3000;
  std::int16_t emitter_tilt_cdeg = 0;
  // The hearing model the robot's core judges by (core::HearingModel: 0 sector, 1 beam) and
  // the beam link's constants (each beacon has its R0).
  geometry::HearingModel hearing_model = geometry::HearingModel::sector;
  std::uint32_t beam_ka_micro = 0;
  std::int32_t beam_floor_mdb = 0;
  std::uint32_t beam_absorption_udb_m = 0;
  RadioPlan radio;
  // One zone (all beacons, the house's channel) unless there are more beacons than
  // FirmwareOptions::zone_max_beacons; room_zone[r] is room r's zone.
  std::vector<ZoneModel> zones;
  std::vector<std::uint8_t> room_zone;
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
std::variant<FirmwareModel, geometry::Diagnostic> build_model(const geometry::PlanFile& plan,
                                                              const FirmwareOptions& options,
                                                              std::vector<geometry::Diagnostic>* warnings);

// Splits the beacons into radio zones when there are more than options.zone_max_beacons and
// gives each beacon its zone, radio ids and each zone its channel (zones.cpp); else one zone of
// every beacon, ids in plan order. model->beacons, rooms and radio must be filled. Fails, naming
// `file` (the plan's) and the plan path, when a room alone needs more ids than a zone has, or
// the zones cannot get distinct channels.
geometry::Result<bool> assign_zones(FirmwareModel* model, const FirmwareOptions& options, const std::string& file);

}  // namespace sappo::firmware_config::detail
