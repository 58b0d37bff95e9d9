// The domain model: a floor plan (SPEC §4) and a set of beacons (SPEC §5), as plain values.
// Files are read and validated by io.hpp; everything here is already checked and normalised
// (outer rings counter-clockwise, system defaults resolved).
#pragma once

#include "sappo/geometry/result.hpp"

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sappo/geometry/types.hpp"

namespace sappo::geometry {

// The physical model's parameters (SPEC §2). A floor plan's `system` block overrides them
// by these exact names.
// The rule that says a beacon hears the robot: SPEC §3's sector or §14's beam. Named in files and
// on the command line as "sector" and "beam", read and written only through the two functions
// below; the values index what is kept per model ([sector, beam]).
enum class HearingModel { sector = 0, beam = 1 };
inline constexpr HearingModel kHearingModels[] = {HearingModel::sector, HearingModel::beam};
std::string_view to_string(HearingModel model);
std::optional<HearingModel> hearing_model_named(std::string_view name);
inline HearingModel other_model(HearingModel model) {
  return model == HearingModel::beam ? HearingModel::sector : HearingModel::beam;
}

struct SystemParams {
  double beacon_height_m = 1.70;   // seed §6.1
  double emitter_height_m = 1.45;  // seed §6.1, §11.2
  double arc_deg = 90.0;           // 4 transducers of 22.5° each
  double cone_deg = 30.0;          // full vertical cone of a beacon transducer
  double tilt_deg = 0.0;           // beacon tilt down from horizontal
  double emitter_cone_deg = 30.0;  // full vertical cone of the robot's ring transducers
  double emitter_tilt_deg = 0.0;   // elevation of the ring transducers' axis (0 = horizontal)
  std::string transducer = "hc-sr04";
  double range_m = 9.0;  // slant range; follows `transducer` unless given
  int ring_sides = 12;   // seed §12: DANI 12, RODI 8
  double ring_side_m = 0.045;
  double ring_gap_m = 0.0;
  double beacon_side_m = 0.045;
  double latency_us = 0.0;
  double sigma_tof_us = 25.0;   // seed §13
  double outlier_share = 0.10;  // seed §13
  double temperature_c = 20.0;
  std::optional<double> humidity_pct;
  double min_cycle_ms = 30.0;  // seed §5, §11.1.1
  double robot_radius_m = 0.20;
  double ceiling_height_m = 2.50;  // seed §3
  double hdop_max = 2.5;
  double target_fraction = 0.95;
  double cable_reach_m = 1.5;
  // Half the width of the corridor a circulation route sweeps (SPEC §18, plan --cover routes).
  double route_half_width_m = 0.30;
  // Which rule says a beacon hears the robot (SPEC §3 conditions 1-3, or the link margin of
  // SPEC §14); line of sight applies to both. The beam_* numbers only matter for beam.
  HearingModel hearing_model = HearingModel::sector;
  double beam_frequency_hz = 40000.0;         // the transducers' carrier
  double beam_piston_radius_m = 0.0063;       // 16 mm cans
  double beam_floor_db = -20.0;               // gain never below this off axis
  std::optional<double> absorption_db_per_m;  // else ISO 9613-1 from temperature, humidity
  std::optional<double> beam_r0_m;            // on-axis range; else calibrated from range_m, cone_deg

  // Checks ranges and consistency; on failure names the parameter and the rule.
  bool IsValid(geometry::FieldError* error) const;
};

// How long one beacon's radio reply with its ACK holds the channel (nRF24L01): our assumption,
// the same for the planner's update rates and the simulator's confirmation cycles.
inline constexpr double kReplySlot_ms = 0.5;

struct Obstacle {
  std::string name;
  Ring polygon;           // counter-clockwise
  double height_m = 3.0;  // its top; default: floor to ceiling, e.g. a pillar
  double base_m = 0.0;    // its bottom: a wall cabinet or a pendant lamp hangs above the floor
  // Whether the robot's centre must keep clear of it: anything reaching below the robot's
  // emitter ring (its top) is in the robot's way; a cabinet above it is not.
  bool in_the_robots_way(double emitter_height_m) const { return base_m < emitter_height_m; }
};

struct Room {
  std::string id;
  std::string name;
  Ring polygon;  // counter-clockwise
  std::vector<Obstacle> obstacles;
  std::vector<Segment> no_mount;  // wall stretches where no beacon may go
  bool outdoor = false;           // a terrace or balcony: planned only when asked
};

struct Opening {
  std::string id;
  std::array<std::string, 2> rooms;  // the segment lies on the first room's boundary
  Segment segment;
  double wall_thickness_m = 0.0;
  bool closed = false;
};

// A place the robot must reach in a room (a charging dock): an end of its circulation routes.
struct Station {
  std::string id;
  std::string room;
  Vec2 point;
};

// A circulation route the user drew: it replaces its room's automatic ones (SPEC §18).
struct Route {
  std::string id;
  std::string room;
  std::vector<Vec2> points;
};

struct FloorPlan {
  std::string name;
  std::string source;  // file it was read from, for messages
  std::vector<Room> rooms;
  std::vector<Opening> openings;
  std::vector<Vec2> outlets;
  std::vector<Station> stations;
  std::vector<Route> routes;
  SystemParams system;
  // Where north is, counter-clockwise from the plan's +x axis, when the plan says (a Sweet Home
  // 3D compass); otherwise 90: +y is north. Names the walls and facings in the report.
  std::optional<double> north_deg;
  double north() const { return north_deg.value_or(90.0); }

  // Index of the room with this id, or -1.
  int room_index(std::string_view id) const;
};

enum class Power { mains, battery };
std::string_view to_string(Power power);

// Whether a beacon of a plan was on the wall before it (`plan --keep`) or added by it; `none`
// in a plan that kept nothing.
enum class BeaconStatus { none, kept, added };
std::string_view to_string(BeaconStatus status);  // "", "kept", "new"

// Slant range of a named transducer (SPEC §2), or nullopt for an unknown name.
std::optional<double> transducer_range_m(std::string_view transducer);

struct Beacon {
  std::string id;
  std::string room;
  double x = 0.0;
  double y = 0.0;
  double z = 1.70;
  double yaw_deg = 0.0;
  double arc_deg = 90.0;
  double tilt_deg = 0.0;
  double cone_deg = 30.0;
  double range_m = 9.0;
  std::string transducer = "hc-sr04";
  Power power = Power::mains;
  // The rooms where it helps localize, with the plan's other beacons (SPEC §18): a plan fills
  // it, the firmware wakes a battery beacon for each. Empty: not known (its own room).
  std::vector<std::string> serves;
  BeaconStatus status = BeaconStatus::none;

  Vec2 position() const { return {x, y}; }
  // Transducers in the receiver array: one per 22.5° of arc (seed §6.1).
  int transducer_count() const;
};

// Mains when an outlet lies within system.cable_reach_m of the beacon (seed §10.4-10.5).
Power power_for(const FloorPlan& plan, Vec2 position);

}  // namespace sappo::geometry
