// sappo_deployment.h, the robot header: the deployment as C tables, then the C++ that loads them
// into the localization core (SPEC §10; docs/firmware.md lists every field).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "c_text.hpp"
#include "header_parts.hpp"
#include "model.hpp"
#include "sappo/firmware_config/deployment.hpp"
#include "sappo/firmware_config/firmware.hpp"

namespace sappo::embedded {
const char* firmware_prelude();      // firmware_config/templates/prelude.h
const char* firmware_robot_core();   // firmware_config/templates/robot_core.hpp
const char* firmware_robot_zones();  // firmware_config/templates/robot_zones.hpp
}  // namespace sappo::embedded

namespace sappo::firmware_config::detail {
namespace {

constexpr unsigned kWakeBurstMs = 5000;  // the robot repeats its wake request this long (seed §10.5)

// What the house section declares and the room table's index types depend on.
struct RoomTotals {
  std::size_t vertices = 0, max_room = 0, wakes = 0, neighbours = 0;
};

RoomTotals room_totals(const FirmwareModel& m) {
  RoomTotals t;
  for (const auto& r : m.rooms) {
    t.vertices += r.vertices_mm.size() / 2;
    t.max_room = std::max(t.max_room, r.vertices_mm.size() / 2);
    t.wakes += r.wake_ids.size();
    t.neighbours += r.neighbours.size();
  }
  return t;
}

// The header comment, the include guard and the C prelude.
std::string robot_opening(const HeaderContext& ctx) {
  std::string out =
      "/* sappo_deployment.h: the SAPPO deployment as the robot needs it: every beacon,\n"
      " * the room polygons, which battery beacons to wake in each room, the ring.\n *\n";
  out += provenance(ctx);
  out += kUnits;
  out +=
      " * C tables for any firmware; with C++ (not AVR) the namespace sappo_deployment at the end\n"
      " * fills the localization core's Deployment from them (the sappo/core/ headers beside\n"
      " * this file). Include it in one translation unit: the tables are static.\n */\n";
  out += "#ifndef SAPPO_DEPLOYMENT_H\n#define SAPPO_DEPLOYMENT_H\n\n";
  out += embedded::firmware_prelude();
  return out;
}

// The counts the tables below are sized by, and the core's capacities.
std::string house_section(const HeaderContext& ctx, const RoomTotals& t) {
  const FirmwareModel& m = ctx.model;
  DefineBlock house;
  house.add("SAPPO_HOUSE_NAME", c_string(ctx.plan.floorplan.name));
  house.add("SAPPO_DEPLOYMENT_BEACONS", c_uint16(m.beacons.size()));
  house.add("SAPPO_DEPLOYMENT_ROOMS", c_uint16(m.rooms.size()));
  house.add("SAPPO_DEPLOYMENT_VERTICES", c_uint16(t.vertices), "all rooms");
  house.add("SAPPO_DEPLOYMENT_MAX_ROOM_VERTICES", c_uint16(t.max_room));
  house.add("SAPPO_DEPLOYMENT_WAKE_IDS", c_uint16(t.wakes), "battery beacons");
  house.add("SAPPO_DEPLOYMENT_NEIGHBOURS", c_uint16(t.neighbours), "room links through open doors");
  std::size_t obstacle_vertices = 0;
  for (const auto& o : m.obstacles) obstacle_vertices += o.vertices_mm.size() / 2;
  house.add("SAPPO_DEPLOYMENT_OPENINGS", c_uint16(m.openings.size()), "where sound crosses a wall");
  house.add("SAPPO_DEPLOYMENT_OBSTACLES", c_uint16(m.obstacles.size()), "furniture that can block a ray");
  house.add("SAPPO_DEPLOYMENT_OBSTACLE_VERTICES", c_uint16(obstacle_vertices));
  // The core's capacities must be at least 1 even where a table is empty.
  house.add("SAPPO_DEPLOYMENT_OPENINGS_CAPACITY", c_uint16(std::max<std::size_t>(1, m.openings.size())));
  house.add("SAPPO_DEPLOYMENT_OBSTACLES_CAPACITY", c_uint16(std::max<std::size_t>(1, m.obstacles.size())));
  house.add("SAPPO_DEPLOYMENT_OBSTACLE_VERTICES_CAPACITY", c_uint16(std::max<std::size_t>(3, obstacle_vertices)));
  return "\n/* House */\n" + house.str();
}

std::string robot_section(const HeaderContext& ctx) {
  const FirmwareModel& m = ctx.model;
  DefineBlock robot;
  robot.add("SAPPO_EMITTER_Z_MM", c_int16(m.emitter_z_mm), "height of the emitter ring");
  robot.add("SAPPO_EMITTER_CONE_CDEG", c_uint16(m.emitter_cone_cdeg), "full vertical cone of the emitters");
  robot.add("SAPPO_ROBOT_RADIUS_MM", c_uint32(m.robot_radius_mm), "its centre keeps this far from walls");
  robot.add("SAPPO_EMITTER_TILT_CDEG", c_int16(m.emitter_tilt_cdeg), "their axis above horizontal");
  robot.add("SAPPO_RING_SIDES", c_uint16(m.ring_sides), "0: a point emitter");
  robot.add("SAPPO_RING_SIDE_UM", c_uint32(m.ring_side_um));
  robot.add("SAPPO_RING_GAP_UM", c_uint32(m.ring_gap_um), "between the two halves");
  robot.add("SAPPO_RING_FIRST_NORMAL_CDEG", c_uint16(m.ring_sides >= 3 ? 18000u / m.ring_sides : 0u),
            "emitter 0 from forward; the cut runs along forward");
  robot.add("SAPPO_RECEIVER_FACES_PER_TURN", c_uint16(m.receiver_faces), "beacon receiver polygon");
  robot.add("SAPPO_RECEIVER_SIDE_UM", c_uint32(m.receiver_side_um));
  robot.add("SAPPO_TEMPERATURE_CDEGC", c_int16(m.temperature_cdegc), "when no sensor reads it");
  robot.add("SAPPO_HUMIDITY_PERMILLE", c_int16(m.humidity_permille), "-1: not known");
  robot.add("SAPPO_SIGMA_TOF_NS", c_uint32(m.sigma_tof_ns), "flight-time noise, 1 sigma");
  robot.add("SAPPO_HDOP_MAX_MILLI", c_uint32(m.hdop_max_milli), "a fix with a higher HDOP is poor geometry");
  const core::RangeFilter filter = ctx.options.filter;
  robot.add("SAPPO_FILTER", c_uint16(static_cast<unsigned>(filter)),
            std::string("the Localizer's filter, sappo::core::RangeFilter: ") + filter_name(filter));
  const double max_sigma_m = ctx.options.motion_max_sigma_m;
  char ratio[16];
  std::snprintf(ratio, sizeof ratio, "%g", core::LocalizerOptions<double>::kMotionPriorSigmaRatio);
  robot.add("SAPPO_MOTION_MAX_SIGMA_UM", c_uint32(static_cast<std::uint32_t>(std::lround(max_sigma_m * 1e6))),
            std::string("motion filter: a fix whose 1 sigma exceeds this is uncertain (its prediction's: ") + ratio +
                " times); 0: never");
  const double late_share = ctx.options.motion_late_share;
  robot.add("SAPPO_MOTION_LATE_SHARE_PPM", c_uint32(static_cast<std::uint32_t>(std::lround(late_share * 1e6))),
            "motion filter: readings taken to be late detections, per million; 0: none");
  robot.add("SAPPO_MIN_CYCLE_MS", c_uint16(m.min_cycle_ms), "bursts at least this far apart");
  robot.add("SAPPO_QUIET_CYCLE", c_uint16(ctx.options.cycle == FirmwareOptions::Cycle::quiet ? 1u : 0u),
            "1: the next burst as soon as no wall bounce can beat a direct path; 0: the echo wait");
  robot.add("SAPPO_WAKE_BURST_MS", c_uint16(kWakeBurstMs), "repeat wake requests this long");
  return "\n/* Robot, air and timing */\n" + robot.str();
}

std::string hearing_section(const FirmwareModel& m) {
  DefineBlock hearing;
  const bool beam = m.hearing_model == geometry::HearingModel::beam;
  hearing.add("SAPPO_HEARING_SECTOR", c_uint16(0), "sappo::core::HearingModel::kSector");
  hearing.add("SAPPO_HEARING_BEAM", c_uint16(1), "sappo::core::HearingModel::kBeam");
  hearing.add("SAPPO_HEARING_MODEL", beam ? "SAPPO_HEARING_BEAM" : "SAPPO_HEARING_SECTOR",
              beam ? "the beam link margin (SPEC §14)" : "the sector: range, arc, cones (SPEC §3)");
  hearing.add("SAPPO_BEAM_KA_MICRO", c_uint32(m.beam_ka_micro), beam ? "k·a, millionths" : "beam model only");
  hearing.add("SAPPO_BEAM_FLOOR_MDB", c_int32(m.beam_floor_mdb),
              beam ? "gain floor, thousandths of a dB" : "beam model only");
  hearing.add("SAPPO_BEAM_ABSORPTION_UDB_M", c_uint32(m.beam_absorption_udb_m),
              beam ? "air absorption, millionths of a dB per metre" : "beam model only");
  return "\n/* Hearing model: how the core predicts which beacons hear the robot (gating, echoes,\n"
         " * expected beacons); each beacon's on-axis range R0 is in sappo_beacons (beam_r0_um). */\n" +
         hearing.str();
}

std::string radio_section(const HeaderContext& ctx) {
  DefineBlock radio;
  add_radio(radio, ctx);
  add_schedule(radio);
  std::string out =
      "\n/* Radio (the beacons' own addresses are in sappo_beacons) and the battery schedule */\n" + radio.str();
  out +=
      "static const uint8_t sappo_nrf_robot_address[SAPPO_NRF_ADDRESS_WIDTH] SAPPO_PROGMEM "
      "SAPPO_UNUSED =\n    " +
      address_bytes(ctx.model.radio.robot_address) + ";\n";
  return out;
}

std::string beacon_table(const FirmwareModel& m) {
  std::string out = R"(
/* Beacons, in plan order: index i has radio id i + 1. */
typedef struct {
  uint8_t id;           /* radio id */
  uint8_t room;         /* index into sappo_rooms */
  uint8_t power;        /* SAPPO_POWER_MAINS or SAPPO_POWER_BATTERY */
  uint8_t transducers;
  int32_t x_mm;         /* centre of the receiver polygon */
  int32_t y_mm;
  int16_t z_mm;
  uint16_t yaw_cdeg;    /* centre of the arc */
  uint16_t arc_cdeg;
  uint32_t range_mm;
  uint32_t tof_timeout_us;
  int32_t latency_us;   /* subtract from its flights */
  uint8_t pipe_address[5]; /* least significant byte first */
  uint16_t cone_cdeg;   /* full vertical cone of the receivers */
  int16_t tilt_cdeg;    /* down from horizontal */
  uint32_t beam_r0_um;  /* beam model: on-axis range R0 (0 under the sector) */
} sappo_beacon_t;

)";
  out += "static const sappo_beacon_t sappo_beacons[SAPPO_DEPLOYMENT_BEACONS] SAPPO_PROGMEM SAPPO_UNUSED = {\n";
  for (const auto& b : m.beacons) {
    out += "    {" + c_uint16(b.id) + ", " + c_uint16(b.room) + ", " +
           (b.battery ? "SAPPO_POWER_BATTERY" : "SAPPO_POWER_MAINS") + ", " + c_uint16(b.transducers) + ", " +
           c_int32(b.x_mm) + ", " + c_int32(b.y_mm) + ", " + c_int16(b.z_mm) + ", " + c_uint16(b.yaw_cdeg) + ", " +
           c_uint16(b.arc_cdeg) + ", " + c_uint32(b.range_mm) + ", " + c_uint32(b.tof_timeout_us) + ", " +
           c_int32(b.latency_us) + ", " + address_bytes(b.address) + ", " + c_uint16(b.cone_cdeg) + ", " +
           c_int16(b.tilt_cdeg) + ", " + c_uint32(b.beam_r0_um) + "}, /* " + c_comment_text(b.name) + " */\n";
  }
  out += "};\n";
  std::vector<std::string> names;
  for (const auto& b : m.beacons) names.push_back(c_string(b.name));
  out += "static const char* const sappo_beacon_names[SAPPO_DEPLOYMENT_BEACONS] SAPPO_UNUSED =\n    " +
         c_initializer(names, 4) + ";\n";
  return out;
}

std::string room_table(const FirmwareModel& m, std::size_t wakes) {
  // More than 255 battery beacons (a house of radio zones) need a 16-bit index into the wake list.
  const char* first_wake = wakes > 255 ? "  uint16_t first_wake;      /* into sappo_wake_ids */"
                                       : "  uint8_t first_wake;       /* into sappo_wake_ids */";
  std::string out = R"(
/* Rooms, in floor plan order: polygon (counter-clockwise), the battery beacons to wake on
 * entering (seed §10.5), and the rooms an open opening leads to (wake theirs ahead). */
typedef struct {
  uint16_t first_vertex;    /* into sappo_room_vertices_mm */
  uint16_t vertex_count;
)";
  out += first_wake;
  out += R"(
  uint8_t wake_count;
  uint16_t first_neighbour; /* into sappo_room_neighbours */
  uint8_t neighbour_count;
} sappo_room_t;

)";
  out += "static const sappo_room_t sappo_rooms[SAPPO_DEPLOYMENT_ROOMS] SAPPO_PROGMEM SAPPO_UNUSED = {\n";
  std::size_t v0 = 0, w0 = 0, n0 = 0;
  std::vector<std::string> verts, wake_ids, links, room_names;
  for (const auto& r : m.rooms) {
    const std::size_t nv = r.vertices_mm.size() / 2;
    out += "    {" + c_uint16(v0) + ", " + c_uint16(nv) + ", " + c_uint16(w0) + ", " + c_uint16(r.wake_ids.size()) +
           ", " + c_uint16(n0) + ", " + c_uint16(r.neighbours.size()) + "}, /* " + c_comment_text(r.id) + " */\n";
    for (std::size_t i = 0; i < nv; ++i) {
      std::string vertex = "{";
      vertex += c_int32(r.vertices_mm[2 * i]) + ", " + c_int32(r.vertices_mm[2 * i + 1]) + "}";
      verts.push_back(std::move(vertex));
    }
    for (auto id : r.wake_ids) wake_ids.push_back(c_uint16(id));
    for (auto n : r.neighbours) links.push_back(c_uint16(n));
    room_names.push_back(c_string(r.id));
    v0 += nv;
    w0 += r.wake_ids.size();
    n0 += r.neighbours.size();
  }
  out += "};\n";
  out += "static const char* const sappo_room_names[SAPPO_DEPLOYMENT_ROOMS] SAPPO_UNUSED =\n    " +
         c_initializer(room_names, 4) + ";\n";
  out +=
      "static const int32_t sappo_room_vertices_mm[SAPPO_DEPLOYMENT_VERTICES][2] SAPPO_PROGMEM "
      "SAPPO_UNUSED =\n    " +
      c_initializer(verts, 4) + ";\n";
  // C has no empty arrays: a table with no entries keeps one unused 0.
  if (wake_ids.empty()) wake_ids.push_back("0U /* none */");
  if (links.empty()) links.push_back("0U /* none */");
  out +=
      "static const uint8_t sappo_wake_ids[] SAPPO_PROGMEM SAPPO_UNUSED =\n    " + c_initializer(wake_ids, 4) + ";\n";
  out += "static const uint8_t sappo_room_neighbours[] SAPPO_PROGMEM SAPPO_UNUSED =\n    " + c_initializer(links, 4) +
         ";\n";
  return out;
}

// Openings and obstacles: what the core's line of sight and navigable region are made of.
std::string sight_tables(const FirmwareModel& m) {
  std::string out = R"(
/* Line of sight and the navigable region, as the planner models them (SPEC §3): open openings
 * let sound (and the robot) through the room boundaries (through a thick wall, both sides of
 * the passage); furniture taller than the lower end of a ray blocks it where the ray passes
 * between its base and top, and furniture reaching below the emitters keeps the robot's centre
 * SAPPO_ROBOT_RADIUS_MM away. */
typedef struct {
  uint16_t first_vertex;  /* into sappo_obstacle_vertices_mm */
  uint16_t vertex_count;
  uint16_t height_mm;
  uint8_t room;
  uint16_t base_mm;       /* 0: on the floor; else it hangs from here up to height_mm */
} sappo_obstacle_t;

)";
  std::vector<std::string> openings, obstacles, obstacle_verts;
  for (const auto& o : m.openings) {
    openings.push_back("{" + c_int32(o.mm[0]) + ", " + c_int32(o.mm[1]) + ", " + c_int32(o.mm[2]) + ", " +
                       c_int32(o.mm[3]) + "} /* " + c_comment_text(o.id) + " */");
  }
  std::size_t ov = 0;
  for (const auto& o : m.obstacles) {
    const std::size_t nv = o.vertices_mm.size() / 2;
    obstacles.push_back("{" + c_uint16(ov) + ", " + c_uint16(nv) + ", " + c_uint16(o.height_mm) + ", " +
                        c_uint16(o.room) + ", " + c_uint16(o.base_mm) + "} /* " + c_comment_text(o.name) + " */");
    for (std::size_t i = 0; i < nv; ++i) {
      obstacle_verts.push_back("{" + c_int32(o.vertices_mm[2 * i]) + ", " + c_int32(o.vertices_mm[2 * i + 1]) + "}");
    }
    ov += nv;
  }
  if (openings.empty()) openings.push_back("{0, 0, 0, 0} /* none */");
  if (obstacles.empty()) obstacles.push_back("{0U, 0U, 0U, 0U, 0U} /* none */");
  while (obstacle_verts.size() < 3) obstacle_verts.push_back("{0, 0} /* none */");
  out +=
      "static const int32_t sappo_openings_mm[SAPPO_DEPLOYMENT_OPENINGS_CAPACITY][4] SAPPO_PROGMEM SAPPO_UNUSED =\n   "
      " " +
      c_initializer(openings, 4) + ";\n";
  out +=
      "static const sappo_obstacle_t sappo_obstacles[SAPPO_DEPLOYMENT_OBSTACLES_CAPACITY] SAPPO_PROGMEM SAPPO_UNUSED "
      "=\n    " +
      c_initializer(obstacles, 4) + ";\n";
  out +=
      "static const int32_t sappo_obstacle_vertices_mm[SAPPO_DEPLOYMENT_OBSTACLE_VERTICES_CAPACITY][2] SAPPO_PROGMEM "
      "SAPPO_UNUSED =\n    " +
      c_initializer(obstacle_verts, 4) + ";\n";
  return out;
}

// The robot header's zone tables: each zone's channel, rooms and members, each room's zone.
std::string robot_zone_tables(const HeaderContext& ctx) {
  const FirmwareModel& m = ctx.model;
  std::size_t members = 0, largest = 0;
  for (const auto& z : m.zones) {
    members += z.members.size();
    largest = std::max(largest, z.members.size());
  }
  DefineBlock d;
  d.add("SAPPO_ZONES", c_uint16(m.zones.size()), "radio zones, each on its own channel with ids 1..254");
  d.add("SAPPO_ZONE_MAX_BEACONS", c_uint16(largest), "the largest zone table: the core's capacity");
  d.add("SAPPO_ZONE_MEMBERS", c_uint16(members), "all zone tables");
  d.add("SAPPO_ZONE_SEARCH_CYCLES", c_uint16(20), "bursts without a usable fix before trying the next zone");
  std::string out = R"(
/* Radio zones (docs/firmware.md §4.1). More beacons than one id space holds: the rooms are
 * grouped into zones, each on its own nRF24L01 channel with its own radio ids 1..254. A zone's
 * table lists its members: the beacons mounted in its rooms (home), then those of other zones
 * that hear its floor or 0.3 m beyond it (guests; they report on this channel too). Member k
 * has radio id k + 1 on the zone's channel. Listen to the zone of the room the robot is in:
 * sappo_deployment::Zones does (load_zone() loads one zone's table into the core; load() does
 * not fit the ids of a zoned house). Borders need no more: both tables cover them. */
)";
  out += d.str();
  out += R"(typedef struct {
  uint8_t channel;        /* nRF24L01 channel of its beacons' reports */
  uint8_t home_count;     /* members 0..home_count-1 are mounted in its rooms */
  uint16_t first_member;  /* into sappo_zone_members */
  uint16_t member_count;  /* radio ids 1..member_count */
  int32_t min_x_mm;       /* bounding box of its rooms */
  int32_t min_y_mm;
  int32_t max_x_mm;
  int32_t max_y_mm;
} sappo_zone_t;

)";
  out += "static const sappo_zone_t sappo_zones[SAPPO_ZONES] SAPPO_PROGMEM SAPPO_UNUSED = {\n";
  std::size_t first = 0;
  std::vector<std::string> list, room_zone, beacon_zone;
  for (std::size_t z = 0; z < m.zones.size(); ++z) {
    const auto& zone = m.zones[z];
    out += "    {" + c_uint16(static_cast<unsigned>(zone.channel)) + ", " + c_uint16(zone.home) + ", " +
           c_uint16(first) + ", " + c_uint16(zone.members.size()) + ", " + c_int32(zone.box_mm[0]) + ", " +
           c_int32(zone.box_mm[1]) + ", " + c_int32(zone.box_mm[2]) + ", " + c_int32(zone.box_mm[3]) + "}, /* zone " +
           std::to_string(z) + ": " + std::to_string(zone.rooms.size()) + " rooms */\n";
    for (auto b : zone.members) list.push_back(c_uint16(b));
    first += zone.members.size();
  }
  out += "};\n";
  for (auto z : m.room_zone) room_zone.push_back(c_uint16(z));
  for (const auto& b : m.beacons) beacon_zone.push_back(c_uint16(b.zone));
  out += "/* Each zone's members, index into sappo_beacons: member k of a zone has radio id k + 1 there. */\n";
  out += "static const uint16_t sappo_zone_members[SAPPO_ZONE_MEMBERS] SAPPO_PROGMEM SAPPO_UNUSED =\n    " +
         c_initializer(list, 4) + ";\n";
  out += "/* The zone of each room (listen to it there) and of each beacon (sappo_beacons[i].id is its id there). */\n";
  out += "static const uint8_t sappo_room_zone[SAPPO_DEPLOYMENT_ROOMS] SAPPO_PROGMEM SAPPO_UNUSED =\n    " +
         c_initializer(room_zone, 4) + ";\n";
  out += "static const uint8_t sappo_beacon_zone[SAPPO_DEPLOYMENT_BEACONS] SAPPO_PROGMEM SAPPO_UNUSED =\n    " +
         c_initializer(beacon_zone, 4) + ";\n";
  return out;
}

}  // namespace

std::string robot_header(const HeaderContext& ctx) {
  const FirmwareModel& m = ctx.model;
  const RoomTotals totals = room_totals(m);
  std::string out = robot_opening(ctx);
  out += house_section(ctx, totals);
  out += robot_section(ctx);
  out += hearing_section(m);
  out += radio_section(ctx);
  out += beacon_table(m);
  out += room_table(m, totals.wakes);
  out += sight_tables(m);
  if (m.zones.size() > 1) out += robot_zone_tables(ctx);
  out += embedded::firmware_robot_core();
  if (m.zones.size() > 1) out += embedded::firmware_robot_zones();
  out += "\n#endif /* SAPPO_DEPLOYMENT_H */\n";
  return out;
}

}  // namespace sappo::firmware_config::detail
