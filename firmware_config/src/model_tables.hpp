// The FirmwareModel's integers as the core's table source (core/tables.hpp): the numbers the
// robot's header carries, read by the very function the robot reads its header with.
#pragma once

#include <cstdint>
#include <vector>

#include "model.hpp"
#include "sappo/core/tables.hpp"

namespace sappo::firmware_config::detail {

struct ModelTables {
  const FirmwareModel& m;
  // Null: every beacon with its own id. Else these plan indices, member k with radio id k + 1,
  // as a zone's table in the robot header (sappo_deployment::load_zone) lists them.
  const std::vector<std::uint16_t>* members = nullptr;

  core::TableRobot robot() const {
    return {m.emitter_z_mm,         m.ring_sides,
            m.ring_side_um,         m.ring_gap_um,
            m.receiver_faces,       m.receiver_side_um,
            m.robot_radius_mm,      m.emitter_cone_cdeg,
            m.emitter_tilt_cdeg,    static_cast<std::uint8_t>(m.hearing_model),
            m.beam_ka_micro,        m.beam_floor_mdb,
            m.beam_absorption_udb_m};
  }
  int openings() const { return static_cast<int>(m.openings.size()); }
  const std::int32_t* opening_mm(int i) const { return m.openings[static_cast<std::size_t>(i)].mm; }
  int obstacles() const { return static_cast<int>(m.obstacles.size()); }
  core::TableObstacle obstacle(int k) const {
    const auto& o = m.obstacles[static_cast<std::size_t>(k)];
    return {{static_cast<int>(o.vertices_mm.size() / 2), o.vertices_mm.data()}, o.height_mm, o.base_mm};
  }
  int rooms() const { return static_cast<int>(m.rooms.size()); }
  core::TablePolygon room(int r) const {
    const auto& v = m.rooms[static_cast<std::size_t>(r)].vertices_mm;
    return {static_cast<int>(v.size() / 2), v.data()};
  }
  int beacons() const { return static_cast<int>(members ? members->size() : m.beacons.size()); }
  core::TableBeacon beacon(int i) const {
    const auto k = static_cast<std::size_t>(i);
    const auto& b = m.beacons[members ? (*members)[k] : k];
    const auto id = members ? static_cast<std::uint8_t>(i + 1) : b.id;
    return {id,         b.room,     b.transducers, b.x_mm,      b.y_mm,      b.z_mm,      b.yaw_cdeg,
            b.arc_cdeg, b.range_mm, b.latency_us,  b.cone_cdeg, b.tilt_cdeg, b.beam_r0_um};
  }
};

}  // namespace sappo::firmware_config::detail
