#include "model.hpp"

#include "sappo/geometry/walls.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <sstream>
#include <type_traits>

#include "sappo/core/beam.hpp"
#include "sappo/core/ranging.hpp"
#include "sappo/geometry/text.hpp"

namespace sappo::firmware_config::detail {
namespace {

using geometry::Diagnostic;

// A float holds every integer up to 2^24: beyond ±16777.215 m the robot's single-precision
// core cannot tell millimetres apart.
constexpr double kFloatExactMm = 16777216.0;

std::string num(double v) { return geometry::general(v, 12); }

struct Failure {
  Diagnostic diagnostic;
};

class Converter {
 public:
  Converter(std::string file, std::vector<Diagnostic>* warnings) : file_(std::move(file)), warnings_(warnings) {}

  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const std::string& path, const std::string& message) const {
    throw Failure{Diagnostic{file_, path, message}};
  }
  void warn(const std::string& path, const std::string& message) const {
    warnings_->push_back(Diagnostic{file_, path, message});
  }

  // Rounds value·scale to the nearest integer of type I, or fails naming the header's range.
  template <class I>
  I integer(double value, double scale, const std::string& path, const char* what, const char* unit) const {
    const double scaled = value * scale;
    constexpr auto lo = static_cast<double>(std::numeric_limits<I>::min());
    constexpr auto hi = static_cast<double>(std::numeric_limits<I>::max());
    const double rounded = std::isfinite(scaled) ? std::nearbyint(scaled) : scaled;
    if (!(rounded >= lo && rounded <= hi)) {
      fail(path, std::string(what) + " " + num(value) + " is beyond the headers' " + type_name<I>() + " range of " +
                     num(lo / scale) + ".." + num(hi / scale) + " " + unit + " (stored in units of " +
                     num(1.0 / scale) + " " + unit + ")");
    }
    return static_cast<I>(rounded);
  }

  // A coordinate in mm, with the float-precision warning given once.
  std::int32_t coordinate_mm(double value_m, const std::string& path, const char* what) {
    const auto mm = integer<std::int32_t>(value_m, 1000.0, path, what, "m");
    if (!warned_float_ && std::fabs(static_cast<double>(mm)) > kFloatExactMm) {
      warned_float_ = true;
      warn(path, std::string(what) + " " + num(value_m) +
                     " m is beyond ±16777.216 m, where a float no longer holds every millimetre:"
                     " the robot's single-precision core loses precision; move the floor "
                     "plan's origin into the house");
    }
    return mm;
  }

  // A polygon's vertices in mm, x0, y0, x1, ... appended to `out`; `count` sums the vertices of
  // every polygon of a kind (`what`), which the robot header indexes in 16 bits. `where` names
  // the element the count fails on, `vertex_path` the vertices ("...polygon", then "[v]").
  void polygon_mm(const geometry::Ring& polygon, const std::string& where, const std::string& vertex_path,
                  const char* what, std::size_t* count, std::vector<std::int32_t>* out) {
    *count += polygon.size();
    if (*count > static_cast<std::size_t>(kMaxVertices)) {
      fail(where, std::string("the ") + what + " have more than " + std::to_string(kMaxVertices) +
                      " vertices in all, beyond the robot header's 16-bit vertex index");
    }
    for (std::size_t v = 0; v < polygon.size(); ++v) {
      const std::string vp = vertex_path + "[" + std::to_string(v) + "]";
      out->push_back(coordinate_mm(polygon[v].x, vp, "x"));
      out->push_back(coordinate_mm(polygon[v].y, vp, "y"));
    }
  }

 private:
  template <class I>
  static const char* type_name() {
    if constexpr (std::is_same_v<I, std::int16_t>)
      return "int16";
    else if constexpr (std::is_same_v<I, std::uint16_t>)
      return "uint16";
    else if constexpr (std::is_same_v<I, std::int32_t>)
      return "int32";
    else if constexpr (std::is_same_v<I, std::uint32_t>)
      return "uint32";
    else
      return "integer";
  }

  std::string file_;
  std::vector<Diagnostic>* warnings_;
  bool warned_float_ = false;
};

// SPEC §14's link of beacon b, as the tool's coverage takes it (coverage::hearing_geometry):
// α_air by ISO 9613-1 (humidity 50 % unless given) unless the plan gives it, R0 given or
// calibrated from the beacon's range and cone.
core::beam::Link<double> beam_link_of(const geometry::Beacon& b, const geometry::SystemParams& s) {
  const double absorption =
      s.absorption_db_per_m
          ? *s.absorption_db_per_m
          : core::beam::air_absorption_db_per_m(s.beam_frequency_hz, s.temperature_c, s.humidity_pct.value_or(50.0));
  return core::beam::plan_link(core::speed_of_sound(s.temperature_c), s.beam_frequency_hz, s.beam_piston_radius_m,
                               s.beam_floor_db, absorption, s.beam_r0_m.value_or(0.0), b.range_m,
                               b.cone_deg * 3.14159265358979323846 / 180.0);
}

std::uint16_t angle_cdeg(double deg) {
  double d = std::fmod(deg, 360.0);
  if (d < 0) d += 360.0;
  auto c = static_cast<long>(std::lround(d * 100.0));
  return static_cast<std::uint16_t>(c % 36000);
}

// beacon_<id>.h with anything but letters, digits, '-' and '_' made '_'.
std::string header_name(const std::string& id) {
  std::string out = "beacon_";
  for (unsigned char c : id) {
    out += (std::isalnum(c) || c == '-' || c == '_') ? static_cast<char>(c) : '_';
  }
  return out + ".h";
}

// Each room's polygon, in floor plan order.
void convert_rooms(const geometry::FloorPlan& fp, Converter& cv, FirmwareModel* model) {
  std::size_t vertices = 0;
  for (std::size_t r = 0; r < fp.rooms.size(); ++r) {
    const auto& room = fp.rooms[r];
    RoomModel rm;
    rm.id = room.id;
    rm.name = room.name;
    const std::string path = "floorplan.rooms[" + std::to_string(r) + "].polygon";
    cv.polygon_mm(room.polygon, path, path, "rooms", &vertices, &rm.vertices_mm);
    model->rooms.push_back(std::move(rm));
  }
}

// Open openings, for the core's line of sight through doors: through a thick wall, both sides
// of its passage.
void convert_openings(const geometry::FloorPlan& fp, Converter& cv, FirmwareModel* model) {
  for (std::size_t i = 0; i < fp.openings.size(); ++i) {
    const auto& o = fp.openings[i];
    if (o.closed) continue;
    const std::string path = "floorplan.openings[" + std::to_string(i) + "].segment";
    const auto& first = fp.rooms[static_cast<std::size_t>(fp.room_index(o.rooms[0]))];
    std::vector<geometry::Segment> sides{o.segment};
    if (o.wall_thickness_m > 0.0) sides.push_back(geometry::opening_far_side(o, first));
    for (const auto& side : sides) {
      OpeningModel om;
      om.id = o.id;
      om.mm[0] = cv.coordinate_mm(side.a.x, path, "x");
      om.mm[1] = cv.coordinate_mm(side.a.y, path, "y");
      om.mm[2] = cv.coordinate_mm(side.b.x, path, "x");
      om.mm[3] = cv.coordinate_mm(side.b.y, path, "y");
      model->openings.push_back(om);
    }
  }
}

// Every obstacle, for the height rule over furniture: the tall ones block rays, all of them keep
// the robot's centre away.
void convert_obstacles(const geometry::FloorPlan& fp, Converter& cv, FirmwareModel* model) {
  std::size_t obstacle_vertices = 0;
  for (std::size_t r = 0; r < fp.rooms.size(); ++r) {
    for (std::size_t k = 0; k < fp.rooms[r].obstacles.size(); ++k) {
      const auto& o = fp.rooms[r].obstacles[k];
      const std::string path = "floorplan.rooms[" + std::to_string(r) + "].obstacles[" + std::to_string(k) + "]";
      ObstacleModel om;
      om.name = o.name;
      om.room = static_cast<std::uint8_t>(r);
      om.height_mm = cv.integer<std::uint16_t>(o.height_m, 1000.0, path + ".height_m", "height_m", "m");
      om.base_mm = cv.integer<std::uint16_t>(o.base_m, 1000.0, path + ".base_m", "base_m", "m");
      cv.polygon_mm(o.polygon, path, path + ".polygon", "obstacles", &obstacle_vertices, &om.vertices_mm);
      model->obstacles.push_back(std::move(om));
    }
  }
}

// Each room's neighbours: the rooms an open opening leads to.
void link_rooms(const geometry::FloorPlan& fp, FirmwareModel* model) {
  for (const auto& opening : fp.openings) {
    if (opening.closed) continue;
    const int a = fp.room_index(opening.rooms[0]);
    const int b = fp.room_index(opening.rooms[1]);
    if (a < 0 || b < 0 || a == b) continue;
    auto link = [&](int from, int to) {
      auto& list = model->rooms[static_cast<std::size_t>(from)].neighbours;
      const auto id = static_cast<std::uint8_t>(to);
      if (std::find(list.begin(), list.end(), id) == list.end()) list.push_back(id);
    };
    link(a, b);
    link(b, a);
  }
}

// The hearing model: under the beam, the link's constants for the robot's core (under the
// sector they stay 0, so that a sector plan's headers do not depend on unused numbers).
void convert_hearing(const geometry::PlanFile& plan, Converter& cv, FirmwareModel* model) {
  const geometry::SystemParams& sys = plan.floorplan.system;
  const bool beam = sys.hearing_model == geometry::HearingModel::beam;
  model->hearing_model = sys.hearing_model;
  if (beam && !plan.beacons.empty()) {
    const core::beam::Link<double> link = beam_link_of(plan.beacons.front(), sys);
    model->beam_ka_micro = cv.integer<std::uint32_t>(link.k_a, 1e6, "floorplan.system.beam_piston_radius_m", "k·a", "");
    model->beam_floor_mdb =
        cv.integer<std::int32_t>(link.floor_db, 1000.0, "floorplan.system.beam_floor_db", "beam_floor_db", "dB");
    model->beam_absorption_udb_m = cv.integer<std::uint32_t>(
        link.absorption_db_m, 1e6, "floorplan.system.absorption_db_per_m", "the air absorption", "dB/m");
  }
}

// The system's numbers: the robot, the air, the arrays and the timing. Returns the sync
// latency, which every beacon header carries.
std::int32_t convert_system(const geometry::SystemParams& sys, const FirmwareOptions& options, Converter& cv,
                            FirmwareModel* model) {
  model->robot_radius_mm =
      cv.integer<std::uint32_t>(sys.robot_radius_m, 1000.0, "floorplan.system.robot_radius_m", "robot_radius_m", "m");
  model->emitter_cone_cdeg = cv.integer<std::uint16_t>(sys.emitter_cone_deg, 100.0, "floorplan.system.emitter_cone_deg",
                                                       "emitter_cone_deg", "°");
  model->emitter_tilt_cdeg = cv.integer<std::int16_t>(sys.emitter_tilt_deg, 100.0, "floorplan.system.emitter_tilt_deg",
                                                      "emitter_tilt_deg", "°");
  model->coldest_c = options.coldest_c;
  model->coldest_speed_mps = core::speed_of_sound(options.coldest_c);
  model->timeout_margin = options.timeout_margin;
  model->ring_sides = static_cast<std::uint8_t>(sys.ring_sides);
  model->ring_side_um =
      cv.integer<std::uint32_t>(sys.ring_side_m, 1e6, "floorplan.system.ring_side_m", "ring_side_m", "m");
  model->ring_gap_um = cv.integer<std::uint32_t>(sys.ring_gap_m, 1e6, "floorplan.system.ring_gap_m", "ring_gap_m", "m");
  model->receiver_side_um =
      cv.integer<std::uint32_t>(sys.beacon_side_m, 1e6, "floorplan.system.beacon_side_m", "beacon_side_m", "m");
  model->emitter_z_mm = cv.integer<std::int16_t>(sys.emitter_height_m, 1000.0, "floorplan.system.emitter_height_m",
                                                 "emitter_height_m", "m");
  model->sigma_tof_ns =
      cv.integer<std::uint32_t>(sys.sigma_tof_us, 1000.0, "floorplan.system.sigma_tof_us", "sigma_tof_us", "us");
  model->hdop_max_milli = cv.integer<std::uint32_t>(sys.hdop_max, 1000.0, "floorplan.system.hdop_max", "hdop_max", "");
  model->temperature_cdegc =
      cv.integer<std::int16_t>(sys.temperature_c, 100.0, "floorplan.system.temperature_c", "temperature_c", "°C");
  if (sys.humidity_pct) {
    model->humidity_permille =
        cv.integer<std::int16_t>(*sys.humidity_pct, 10.0, "floorplan.system.humidity_pct", "humidity_pct", "%");
  }
  model->min_cycle_ms =
      cv.integer<std::uint16_t>(sys.min_cycle_ms, 1.0, "floorplan.system.min_cycle_ms", "min_cycle_ms", "ms");
  return cv.integer<std::int32_t>(sys.latency_us, 1.0, "floorplan.system.latency_us", "latency_us", "us");
}

// Beacon i of the plan. `files` maps each header name given so far to its beacon, so that two
// beacons are never written to one file.
BeaconModel convert_beacon(const geometry::PlanFile& plan, std::size_t i, std::int32_t latency_us,
                           const FirmwareOptions& options, std::map<std::string, std::size_t>* files, Converter& cv) {
  const geometry::FloorPlan& fp = plan.floorplan;
  const geometry::SystemParams& sys = fp.system;
  const bool beam = sys.hearing_model == geometry::HearingModel::beam;
  const auto& b = plan.beacons[i];
  const std::string path = "beacons[" + std::to_string(i) + "]";
  BeaconModel bm;
  bm.id = static_cast<std::uint8_t>(i + 1);
  bm.name = b.id;
  bm.file = header_name(b.id);
  if (auto [it, fresh] = files->emplace(bm.file, i); !fresh) {
    cv.fail(path + ".id", "'" + b.id + "' and beacons[" + std::to_string(it->second) + "] '" +
                              plan.beacons[it->second].id + "' would both be written to " + bm.file + "; rename one");
  }
  const int room = fp.room_index(b.room);
  if (room < 0) cv.fail(path + ".room", "unknown room '" + b.room + "'");
  bm.room = static_cast<std::uint8_t>(room);
  bm.x_mm = cv.coordinate_mm(b.x, path + ".x", "x");
  bm.y_mm = cv.coordinate_mm(b.y, path + ".y", "y");
  bm.z_mm = cv.integer<std::int16_t>(b.z, 1000.0, path + ".z", "z", "m");
  bm.yaw_cdeg = angle_cdeg(b.yaw_deg);
  bm.arc_cdeg = cv.integer<std::uint16_t>(b.arc_deg, 100.0, path + ".arc_deg", "arc_deg", "°");
  bm.tilt_cdeg = cv.integer<std::int16_t>(b.tilt_deg, 100.0, path + ".tilt_deg", "tilt_deg", "°");
  bm.cone_cdeg = cv.integer<std::uint16_t>(b.cone_deg, 100.0, path + ".cone_deg", "cone_deg", "°");
  const int transducers = b.transducer_count();
  if (transducers < 1 || transducers > 16) {
    cv.fail(path + ".arc_deg",
            "gives " + std::to_string(transducers) + " transducers; a beacon has 1..16 (one per 22.5°)");
  }
  bm.transducers = static_cast<std::uint8_t>(transducers);
  for (int j = 0; j < transducers; ++j) {
    bm.axis_cdeg.push_back(angle_cdeg(b.yaw_deg - b.arc_deg / 2.0 + (j + 0.5) * b.arc_deg / transducers));
  }
  bm.transducer = b.transducer;
  bm.range_mm = cv.integer<std::uint32_t>(b.range_m, 1000.0, path + ".range_m", "range_m", "m");
  if (beam) {
    const double r0 = beam_link_of(b, sys).r0_m;
    bm.beam_r0_um = cv.integer<std::uint32_t>(r0, 1e6, sys.beam_r0_m ? "floorplan.system.beam_r0_m" : path,
                                              sys.beam_r0_m ? "beam_r0_m"
                                                            : "the beam model's R0 (calibrated from "
                                                              "range_m, cone_deg and the system's beam_* numbers; "
                                                              "floorplan.system.beam_r0_m sets it)",
                                              "m");
  }
  // The longest flight: the whole reach at the coldest temperature, plus the margin, plus a
  // late sync detection.
  bm.reach_m = hearing_reach_m(b, sys);
  const double flight_us = tof_timeout_us(bm.reach_m, static_cast<double>(latency_us), options);
  bm.tof_timeout_us =
      cv.integer<std::uint32_t>(std::ceil(flight_us), 1.0, path + ".range_m", "time-of-flight timeout", "us");
  bm.latency_us = latency_us;
  bm.battery = b.power == geometry::Power::battery;
  return bm;
}

// The house's radio identity (channel, addresses, sync code) and each beacon's pipe address.
void plan_house_radio(const geometry::PlanFile& plan, const FirmwareOptions& options, FirmwareModel* model) {
  const geometry::FloorPlan& fp = plan.floorplan;
  const std::string key = !options.radio_key.empty() ? options.radio_key
                          : !fp.name.empty()         ? fp.name
                                                     : std::string("sappo");
  model->radio = plan_radio(key, static_cast<int>(plan.beacons.size()), options.nrf_channel);
  for (std::size_t i = 0; i < model->beacons.size(); ++i) {
    model->beacons[i].address = model->radio.beacon_addresses[i];
  }
}

// Wake lists (seed §10.5): a battery beacon wakes for every room it serves (SPEC §18: the
// plan says which; a beacon file that does not, for its own room), under its radio id in
// that room's zone: its own id at home, its guest id where it reports as a guest. A zone's
// guests are every beacon that hears its floor, so a served room's zone always has it.
void add_wake_lists(const geometry::PlanFile& plan, FirmwareModel* model) {
  const geometry::FloorPlan& fp = plan.floorplan;
  for (std::size_t i = 0; i < model->beacons.size(); ++i) {
    const auto& b = model->beacons[i];
    if (!b.battery) continue;
    std::vector<std::size_t> rooms;
    for (const auto& id : plan.beacons[i].serves) rooms.push_back(static_cast<std::size_t>(fp.room_index(id)));
    if (rooms.empty()) rooms.push_back(b.room);
    for (const std::size_t r : rooms) {
      const std::uint8_t zone = model->room_zone.empty() ? b.zone : model->room_zone[r];
      std::optional<std::uint8_t> id;
      if (zone == b.zone) id = b.id;
      for (const auto& [z, guest] : b.guest_of) {
        if (!id && z == zone) id = guest;
      }
      if (id) model->rooms[r].wake_ids.push_back(*id);
    }
  }
}

// A channel given by hand that Wi-Fi crowds, or outside the band most countries allow.
void warn_about_channel(const FirmwareOptions& options, const Converter& cv) {
  if (options.nrf_channel) {
    const int ch = *options.nrf_channel;
    if (overlaps_busy_wifi(ch)) {
      cv.warn("(options)", "nRF24L01 channel " + std::to_string(ch) + " (" + std::to_string(2400 + ch) +
                               " MHz) overlaps Wi-Fi channel 1, 6 or 11; 74..81 are clear");
    } else if (ch > 83) {
      cv.warn("(options)", "nRF24L01 channel " + std::to_string(ch) + " (" + std::to_string(2400 + ch) +
                               " MHz) is above the 2400-2483.5 MHz ISM band most countries allow");
    }
  }
}

FirmwareModel build(const geometry::PlanFile& plan, const FirmwareOptions& options, Converter& cv) {
  const geometry::FloorPlan& fp = plan.floorplan;
  FirmwareModel model;
  if (fp.rooms.size() > static_cast<std::size_t>(kMaxRooms)) {
    cv.fail("floorplan.rooms[" + std::to_string(kMaxRooms) + "]",
            "room " + std::to_string(kMaxRooms + 1) + " of " + std::to_string(fp.rooms.size()) +
                ": the headers' room index is one byte, so a house holds at most " + std::to_string(kMaxRooms) +
                " rooms");
  }
  if (plan.beacons.empty()) cv.fail("beacons", "the plan has no beacons: nothing to configure");
  convert_rooms(fp, cv, &model);
  convert_openings(fp, cv, &model);
  convert_obstacles(fp, cv, &model);
  link_rooms(fp, &model);
  convert_hearing(plan, cv, &model);
  const std::int32_t latency_us = convert_system(fp.system, options, cv, &model);
  std::map<std::string, std::size_t> files;
  for (std::size_t i = 0; i < plan.beacons.size(); ++i) {
    model.beacons.push_back(convert_beacon(plan, i, latency_us, options, &files, cv));
  }
  plan_house_radio(plan, options, &model);
  // Beyond one id space: radio zones, each beacon's id in its own (zones.cpp).
  if (auto zoned = assign_zones(&model, options, cv.file()); !zoned.ok()) throw Failure{*zoned.error};
  add_wake_lists(plan, &model);
  warn_about_channel(options, cv);
  return model;
}

}  // namespace

std::variant<FirmwareModel, geometry::Diagnostic> build_model(const geometry::PlanFile& plan,
                                                              const FirmwareOptions& options,
                                                              std::vector<geometry::Diagnostic>* warnings) {
  // The paths are the plan's ("beacons[3]", "floorplan.rooms[0]"): name the plan's file.
  std::string file = !options.plan_label.empty()      ? options.plan_label
                     : !plan.floorplan.source.empty() ? plan.floorplan.source
                                                      : std::string("(plan)");
  std::vector<Diagnostic> local;
  Converter cv(file, &local);
  if (geometry::FieldError why; !options.IsValid(&why)) return Diagnostic{file, "(options) " + why.field, why.rule};
  try {
    FirmwareModel model = build(plan, options, cv);
    warnings->insert(warnings->end(), local.begin(), local.end());
    return model;
  } catch (const Failure& f) {
    return f.diagnostic;
  }
}

}  // namespace sappo::firmware_config::detail

namespace sappo::firmware_config {

double hearing_reach_m(const geometry::Beacon& beacon, const geometry::SystemParams& system) {
  return system.hearing_model == geometry::HearingModel::beam ? detail::beam_link_of(beacon, system).r0_m
                                                              : beacon.range_m;
}

double tof_timeout_us(double range_m, double latency_us, const FirmwareOptions& options) {
  return range_m / core::speed_of_sound(options.coldest_c) * 1e6 * (1.0 + options.timeout_margin) +
         std::max(0.0, latency_us);
}

}  // namespace sappo::firmware_config
