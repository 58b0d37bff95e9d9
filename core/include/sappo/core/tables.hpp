// SAPPO localization core: a Deployment, and the localizer's noise and limits, from the integer
// tables the robot's header carries (millimetres, micrometres, hundredths of a degree; the
// beam model's constants in millionths).
//
// `sappo firmware` writes a plan as those tables (sappo_deployment.h). The robot fills its
// Deployment from them with load_tables(); the tool fills its own from the very same integers
// with this same function, so both see the same house to the last bit of the conversion.
//
// A source is any object with:
//   TableRobot robot() const;
//   int openings() const;   const int32_t* opening_mm(int i) const;  // a.x, a.y, b.x, b.y
//   int obstacles() const;  TableObstacle obstacle(int k) const;
//   int rooms() const;      TablePolygon room(int r) const;
//   int beacons() const;    TableBeacon beacon(int i) const;
#pragma once

#include "sappo/core/deployment.hpp"
#include "sappo/core/localizer.hpp"
#include "sappo/core/ranging.hpp"

namespace sappo::core {

struct TableRobot {
  int16_t emitter_z_mm;
  uint16_t ring_sides;
  uint32_t ring_side_um;
  uint32_t ring_gap_um;
  uint16_t receiver_faces_per_turn;
  uint32_t receiver_side_um;
  uint32_t robot_radius_mm;
  uint16_t emitter_cone_cdeg;
  int16_t emitter_tilt_cdeg;
  // The hearing model (HearingModel: 0 sector, 1 beam) and the beam link's constants, fine
  // enough that their rounding moves a margin by less than 0.002 dB.
  uint8_t hearing_model;
  uint32_t beam_ka_micro;          // k·a, millionths
  int32_t beam_floor_mdb;          // the gain floor, thousandths of a dB
  uint32_t beam_absorption_udb_m;  // α_air, millionths of a dB per metre
};

// A polygon as x0, y0, x1, y1, ... in millimetres.
struct TablePolygon {
  int count;
  const int32_t* xy_mm;
};

struct TableObstacle {
  TablePolygon footprint;
  uint16_t height_mm;
  uint16_t base_mm;  // 0: on the floor
};

struct TableBeacon {
  uint8_t id;
  uint8_t room;
  uint8_t transducers;
  int32_t x_mm;
  int32_t y_mm;
  int16_t z_mm;
  uint16_t yaw_cdeg;
  uint16_t arc_cdeg;
  uint32_t range_mm;
  int32_t latency_us;
  uint16_t cone_cdeg;
  int16_t tilt_cdeg;
  uint32_t beam_r0_um;  // beam model: its on-axis range R0, micrometres
};

// The air and the plan's limits: what LocalizerOptions take from the plan.
struct TableAir {
  int16_t temperature_cdegc;
  int16_t humidity_permille;  // -1: not known
  uint32_t sigma_tof_ns;      // flight-time noise, 1σ
  uint32_t hdop_max_milli;
};

// Where load_tables() stopped: the rule, which table ("openings", "obstacles", "rooms",
// "beacons" or "deployment") and the entry's index in it.
struct TableError {
  const char* why = nullptr;
  const char* table = nullptr;
  int index = -1;
};

namespace detail {
template <class T>
T mm(int32_t v) {
  return T(v) / T(1000);
}
template <class T>
T um(uint32_t v) {
  return T(v) / T(1000000);
}
template <class T>
T cdeg_rad(int32_t v) {
  return T(v) * kPi<T> / T(18000);
}
}  // namespace detail

template <class T, class L, class Source>
bool load_tables(const Source& source, Deployment<T, L>* out, TableError* error = nullptr) {
  using detail::cdeg_rad;
  using detail::mm;
  using detail::um;
  const char* why = nullptr;
  auto fail = [&](const char* table, int index) {
    if (error) *error = {why, table, index};
    return false;
  };
  out->clear();
  const TableRobot robot = source.robot();
  out->emitter_z_m = mm<T>(robot.emitter_z_mm);
  out->ring.sides = robot.ring_sides;
  out->ring.side_m = um<T>(robot.ring_side_um);
  out->ring.gap_m = um<T>(robot.ring_gap_um);
  out->receivers.faces_per_turn = robot.receiver_faces_per_turn;
  out->receivers.side_m = um<T>(robot.receiver_side_um);
  out->robot_radius_m = mm<T>(static_cast<int32_t>(robot.robot_radius_mm));
  out->emitter_cone_rad = cdeg_rad<T>(robot.emitter_cone_cdeg);
  out->emitter_tilt_rad = cdeg_rad<T>(robot.emitter_tilt_cdeg);
  if (robot.hearing_model > 1) {
    why = "hearing_model: must be 0 (sector) or 1 (beam)";
    return fail("deployment", -1);
  }
  out->hearing_model = robot.hearing_model == 1 ? HearingModel::kBeam : HearingModel::kSector;
  out->beam_constants.k_a = um<T>(robot.beam_ka_micro);
  out->beam_constants.floor_db = T(robot.beam_floor_mdb) / T(1000);
  out->beam_constants.absorption_db_m = um<T>(robot.beam_absorption_udb_m);
  for (int i = 0; i < source.openings(); ++i) {
    const int32_t* o = source.opening_mm(i);
    if (!out->add_opening({mm<T>(o[0]), mm<T>(o[1])}, {mm<T>(o[2]), mm<T>(o[3])}, &why)) return fail("openings", i);
  }
  for (int k = 0; k < source.obstacles(); ++k) {
    const TableObstacle o = source.obstacle(k);
    const auto vertex = [&o](int i) { return Vec2<T>{mm<T>(o.footprint.xy_mm[2 * i]), mm<T>(o.footprint.xy_mm[2 * i + 1])}; };
    if (!out->add_obstacle_with(o.footprint.count, vertex, mm<T>(o.height_mm), mm<T>(o.base_mm), &why)) {
      return fail("obstacles", k);
    }
  }
  for (int r = 0; r < source.rooms(); ++r) {
    const TablePolygon p = source.room(r);
    const auto vertex = [&p](int i) { return Vec2<T>{mm<T>(p.xy_mm[2 * i]), mm<T>(p.xy_mm[2 * i + 1])}; };
    if (!out->add_room_with(p.count, vertex, &why)) return fail("rooms", r);
  }
  for (int i = 0; i < source.beacons(); ++i) {
    const TableBeacon b = source.beacon(i);
    BeaconSite<T> site;
    site.id = b.id;
    site.position_m = {mm<T>(b.x_mm), mm<T>(b.y_mm)};
    site.z_m = mm<T>(b.z_mm);
    site.yaw_rad = cdeg_rad<T>(b.yaw_cdeg);
    site.arc_rad = cdeg_rad<T>(b.arc_cdeg);
    site.transducers = b.transducers;
    site.range_m = mm<T>(static_cast<int32_t>(b.range_mm));
    site.latency_us = T(b.latency_us);
    site.room = b.room;
    site.cone_rad = cdeg_rad<T>(b.cone_cdeg);
    site.tilt_rad = cdeg_rad<T>(b.tilt_cdeg);
    site.beam_r0_m = um<T>(b.beam_r0_um);
    if (!out->add_beacon(site, &why)) return fail("beacons", i);
  }
  if (!out->IsValid(&why)) return fail("deployment", -1);
  return true;
}

// The localizer's options for this house: the plan's timing noise at its temperature and
// humidity, and its HDOP limit (a fix above it is kPoorGeometry, as the planner counts it
// unlocalizable). The rest keep the core's defaults.
template <class T>
LocalizerOptions<T> table_options(const TableAir& air) {
  LocalizerOptions<T> o;
  const T c = speed_of_sound(T(air.temperature_cdegc) / T(100));
  o.sigma_range_m = T(air.sigma_tof_ns) * T(1e-9) * c;
  o.humidity_pct = air.humidity_permille < 0 ? T(-1) : T(air.humidity_permille) / T(10);
  o.max_hdop = T(air.hdop_max_milli) / T(1000);
  return o;
}

}  // namespace sappo::core
