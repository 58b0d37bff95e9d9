// SAPPO localization core: the deployment a Localizer works in.
//
// Everything the core knows about the house: each beacon's numeric id, position, height, arc,
// vertical cone and latency; the floor plan (floorplan.hpp: the room polygons, the open
// openings through their walls and the furniture tall enough to block a ray), to tell a fix
// from its mirror image and an echo from a direct reading (hears() is SPEC §3's definition);
// the robot's emitter ring and the beacons' receiver arrays. Capacities are compile-time
// (Limits), storage is inside the object. The robot fills it from sappo_deployment.h (its
// sappo_deployment::load()), the `sappo` tool from a plan (sappo/firmware_config/
// deployment.hpp); both number beacons and rooms in the plan's order.
#pragma once

#include "sappo/core/apothem.hpp"
#include "sappo/core/floorplan.hpp"
#include "sappo/core/geometry.hpp"
#include "sappo/core/scalar.hpp"

namespace sappo::core {

// Compile-time capacities: beacons, rooms, room vertices in all, readings per cycle, the
// longest moving-average window, openings, obstacles and obstacle vertices in all.
template <int Beacons, int Rooms, int Vertices, int Readings = Beacons, int Window = 8,
          int Openings = 64, int Obstacles = 64, int ObstacleVertices = 512>
struct Limits {
  static_assert(Beacons >= 1 && Rooms >= 1 && Vertices >= 3 && Readings >= 2 && Window >= 1 &&
                    Openings >= 1 && Obstacles >= 1 && ObstacleVertices >= 3,
                "capacities too small to localize anything");
  static constexpr int kMaxBeacons = Beacons;
  static constexpr int kMaxRooms = Rooms;
  static constexpr int kMaxVertices = Vertices;
  static constexpr int kMaxReadings = Readings;
  static constexpr int kMaxWindow = Window;
  static constexpr int kMaxOpenings = Openings;
  static constexpr int kMaxObstacles = Obstacles;
  static constexpr int kMaxObstacleVertices = ObstacleVertices;
};

using DefaultLimits = Limits<32, 16, 256, 16, 8>;

template <class T>
struct BeaconSite {
  uint8_t id = 0;       // numeric radio id, 1..254 (0 is the robot, 255 broadcast)
  Vec2<T> position_m;       // centre of its receiver polygon, floor plan frame
  T z_m = T(1.70);
  T yaw_rad = T(0);          // centre of its arc, counter-clockwise from +x
  T arc_rad = kPi<T> / T(2);
  int transducers = 4;
  T range_m = T(9);          // slant range
  T latency_us = T(0);       // sync detection delay, subtracted from its flights (seed §8)
  int room = -1;             // index of the room it is mounted in
  T cone_rad = kPi<T> / T(6);  // full vertical cone of its receivers (30°)
  T tilt_rad = T(0);           // down from horizontal
};

template <class T, class L = DefaultLimits>
class Deployment : public FloorPlan<T, L> {
 public:
  RingGeometry<T> ring;        // the robot's emitters
  ReceiverArray<T> receivers;  // every beacon's receivers
  T emitter_z_m = T(1.45);     // height of the robot's ring
  T emitter_cone_rad = kPi<T> / T(6);  // full vertical cone of the ring's emitters
  T emitter_tilt_rad = T(0);           // their axis above horizontal
  T robot_radius_m = T(0);             // the robot's centre keeps this far from walls and furniture

  void clear() {
    beacon_count_ = 0;
    FloorPlan<T, L>::clear();
  }

  // Appends a beacon (its index is the number added before it). Fails when full, or for an
  // id of 0, 255 or one already used.
  bool add_beacon(const BeaconSite<T>& beacon, const char** error = nullptr) {
    const char* why = nullptr;
    if (beacon_count_ >= L::kMaxBeacons) why = "add_beacon: Limits::kMaxBeacons reached";
    else if (beacon.id == 0 || beacon.id == 255) why = "add_beacon: id must be 1..254";
    else if (index_of_id(beacon.id) >= 0) why = "add_beacon: id already used";
    else if (beacon.transducers < 1) why = "add_beacon: transducers must be >= 1";
    if (error) *error = why;
    if (why) return false;
    beacons_[beacon_count_++] = beacon;
    return true;
  }

  int beacon_count() const { return beacon_count_; }
  const BeaconSite<T>& beacon(int index) const { return beacons_[index]; }
  // Index of the beacon with this radio id, or -1.
  int index_of_id(uint8_t id) const {
    for (int i = 0; i < beacon_count_; ++i) {
      if (beacons_[i].id == id) return i;
    }
    return -1;
  }

  // The core's model of a flight, on the floor: the distance between beacon b's receiver
  // and the robot's emitter for a robot at p, the centre distance less both apothems as
  // projected on the line between the centres (apothem.hpp): the ring's `ring_apothem_m`
  // (ring.mean_projected_apothem() with the heading unknown, worked out once), the
  // receiver's with its deviation clamped `arc_margin_rad` beyond the arc, as the
  // Localizer's option. What a noiseless flight lifts to the slant; the Localizer inverts it.
  T model_floor_distance_m(int b, Vec2<T> p, T ring_apothem_m, T arc_margin_rad) const {
    const BeaconSite<T>& site = beacons_[b];
    const Vec2<T> d = p - site.position_m;
    return norm(d) - ring_apothem_m -
           receivers.projected_apothem(site.yaw_rad, site.arc_rad, site.transducers, math::atan2(d.y, d.x), arc_margin_rad);
  }

  // SPEC §3, "beacon b hears p": within its slant range, its arc, both vertical cones, and in
  // line of sight: the path crosses no room boundary except through an opening, and passes
  // over no obstacle whose top is above the ray there (the ray falls linearly from the
  // beacon's height to the emitter's). A beacon within a centimetre of a wall hangs on it
  // and sees from it. Without rooms every path is clear of walls.
  //
  // `slack` widens (> 0) or narrows (< 0) the range, arc and cone limits, in metres and, for
  // the angles, radians: near a limit a noisy position may fall on either side of it.
  bool hears(int beacon, Vec2<T> p, T slack = T(0)) const {
    const BeaconSite<T>& b = beacons_[beacon];
    const Vec2<T> d = p - b.position_m;
    const T d2 = squared_norm(d);
    const T dz = b.z_m - emitter_z_m;
    const T range = b.range_m + slack;
    if (d2 + dz * dz > range * range) return false;
    if (!ArcTest<T>(b.yaw_rad, b.arc_rad + T(2) * slack).contains(d)) return false;
    // Elevation of the beacon seen from the robot, atan2(dz, d), inside both cones.
    const T horizontal = math::sqrt(d2);
    const T elevation = math::atan2(dz, horizontal);
    const T half = b.cone_rad / T(2) + slack, ring_half = emitter_cone_rad / T(2) + slack;
    if (elevation < b.tilt_rad - half || elevation > b.tilt_rad + half) return false;
    if (elevation < emitter_tilt_rad - ring_half || elevation > emitter_tilt_rad + ring_half) return false;
    return clear_path(beacon, p);
  }

  // The line-of-sight part of hears(): walls (room boundaries but for open openings) and the
  // obstacles' height rule between the beacon and p.
  bool clear_path(int beacon, Vec2<T> p) const {
    const BeaconSite<T>& b = beacons_[beacon];
    return this->sight_clear(b.position_m, unit_vector(b.yaw_rad), b.room, b.z_m, emitter_z_m, p);
  }

  // The first-order wall bounces of a burst from p to beacon `beacon` (image sources,
  // FloorPlan::bounces): the image of p seen inside the beacon's arc and within its slant
  // range, fn(unfolded horizontal length, centre to centre). Returns how many bounces fn was
  // given.
  template <class Fn>
  int for_each_bounce(int beacon, Vec2<T> p, Fn fn) const {
    const BeaconSite<T>& b = beacons_[beacon];
    const T dz = b.z_m - emitter_z_m;
    const T range2 = b.range_m * b.range_m - dz * dz;
    const ArcTest<T> arc(b.yaw_rad, b.arc_rad);
    return this->bounces(b.position_m, range2, arc, p, fn);
  }

  // SPEC §3's navigable region: p at least robot_radius_m − tolerance from every wall (a room
  // boundary not covered by an open opening) and outside every obstacle footprint by as much.
  // Rooms are the caller's business (room_at).
  bool navigable(Vec2<T> p, T tolerance) const { return this->keeps_clear(p, robot_radius_m - tolerance, emitter_z_m); }

  // Checks the ring, the receivers, the height and every beacon's room index.
  bool IsValid(const char** error) const {
    const char* why = nullptr;
    ring.IsValid(&why);
    if (!why) receivers.IsValid(&why);
    if (!why && !(emitter_z_m >= T(0) && emitter_z_m <= T(10))) why = "emitter_z_m: must be in [0, 10]";
    if (!why && beacon_count_ == 0) why = "no beacons";
    if (!why) {
      for (int i = 0; i < beacon_count_ && !why; ++i) {
        if (beacons_[i].room < -1 || beacons_[i].room >= this->room_count()) {
          why = "beacon room: index beyond the rooms added";
        } else if (!(beacons_[i].range_m > T(0))) {
          why = "beacon range_m: must be > 0";
        }
      }
    }
    if (error) *error = why;
    return why == nullptr;
  }

 private:
  BeaconSite<T> beacons_[L::kMaxBeacons];
  int beacon_count_ = 0;
};

}  // namespace sappo::core
