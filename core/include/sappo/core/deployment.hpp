// SAPPO localization core: the deployment a Localizer works in.
//
// Everything the core knows about the house: each beacon's numeric id, position, height, arc,
// vertical cone and latency; the floor plan (floorplan.hpp: the room polygons, the open
// openings through their walls and the furniture tall enough to block a ray), to tell a fix
// from its mirror image and an echo from a direct reading (hears() is the definition of SPEC
// §3, the sector, or of §14, the beam link, as the plan chose: hearing_model);
// the robot's emitter ring and the beacons' receiver arrays. Capacities are compile-time
// (Limits), storage is inside the object. The robot fills it from sappo_deployment.h (its
// sappo_deployment::load()), the `sappo` tool from a plan (sappo/firmware_config/
// deployment.hpp); both number beacons and rooms in the plan's order.
#pragma once

#include "sappo/core/apothem.hpp"
#include "sappo/core/beam.hpp"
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
  T beam_r0_m = T(10.443);     // beam model: its on-axis range R0 (SPEC §14; the defaults' calibration)
};

// How a beacon's hearing is judged before line of sight: SPEC §3's sector (range, arc, both
// vertical cones) or §14's beam link margin.
enum class HearingModel : uint8_t { kSector = 0, kBeam = 1 };

// The beam link's constants the house shares (each beacon has its own R0): k·a, the gain
// floor, α_air. Defaults: the plan's at 20 °C, 50 % (40 kHz, a = 6.3 mm).
template <class T>
struct BeamConstants {
  T k_a = T(4.6134);
  T floor_db = T(-20);
  T absorption_db_m = T(1.318);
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
  HearingModel hearing_model = HearingModel::kSector;
  BeamConstants<T> beam_constants;     // the beam model's (hearing_model kBeam)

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

  // "Beacon b hears p": SPEC §3's sector (within its slant range, its arc, both vertical
  // cones) or §14's beam (link_margin_db() ≥ 0), by hearing_model, and in line of sight: the
  // path crosses no room boundary except through an opening, and passes over no obstacle
  // whose top is above the ray there (the ray falls linearly from the beacon's height to the
  // emitter's). A beacon within a centimetre of a wall hangs on it and sees from it. Without
  // rooms every path is clear of walls.
  //
  // `slack` widens (> 0) or narrows (< 0) the range, arc and cone limits, in metres and, for
  // the angles, radians: near a limit a noisy position may fall on either side of it.
  bool hears(int beacon, Vec2<T> p, T slack = T(0)) const {
    return heard_ignoring_sight(beacon, p, slack) && clear_path(beacon, p);
  }

  // hears() but for line of sight.
  bool heard_ignoring_sight(int beacon, Vec2<T> p, T slack = T(0)) const {
    if (hearing_model == HearingModel::kBeam) return link_margin_db(beacon, p, slack) >= T(0);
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
    return !(elevation < emitter_tilt_rad - ring_half || elevation > emitter_tilt_rad + ring_half);
  }

  // SPEC §14's link margin in dB between beacon b and a robot at p, line of sight aside, as
  // the tool's coverage::beam_margin_db: spreading and air absorption over the slant, the
  // gain of b's best receiver (`transducers` axes 22.5° apart centred on its yaw, tilted down
  // by tilt_rad) and of the ring's worst emitter (horizontal, 180°/sides off in azimuth: the
  // heading is unknown). `slack` > 0 shortens the slant and turns both ends' axes towards
  // the link by so much (metres, radians), < 0 the reverse: hears()'s widening, as the sector's.
  T link_margin_db(int beacon, Vec2<T> p, T slack = T(0)) const {
    const BeaconSite<T>& b = beacons_[beacon];
    const Vec2<T> v = p - b.position_m;
    const T d = norm(v);
    const T dz = b.z_m - emitter_z_m;
    const T s = math::sqrt(d * d + dz * dz);
    const T cos_e = s > T(0) ? d / s : T(1);  // of the elevation below horizontal
    const T sin_e = s > T(0) ? dz / s : T(0);
    const T cos_r = math::cos(b.tilt_rad) * cos_e * best_receiver_cos(b, v, d) + math::sin(b.tilt_rad) * sin_e;
    const T cos_t = cos_e * (ring.sides > 0 ? math::cos(kPi<T> / T(ring.sides)) : T(1));
    const beam::Link<T> link{beam_constants.k_a, beam_constants.floor_db, beam_constants.absorption_db_m, b.beam_r0_m};
    if (slack == T(0)) return beam::margin_db_cos(link, s, cos_t, cos_r);
    const T c = math::cos(slack), sn = math::sin(slack);
    return beam::margin_db_cos(link, s - slack, turned(cos_t, slack, c, sn), turned(cos_r, slack, c, sn));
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
    if (hearing_model == HearingModel::kBeam) {
      // An image is heard where the robot standing there would be (SPEC §14, sight aside).
      return this->bounces(b.position_m, [&](Vec2<T> d) { return link_margin_db(beacon, b.position_m + d) >= T(0); }, p, fn);
    }
    const T range2 = b.range_m * b.range_m - dz * dz;
    const ArcTest<T> arc(b.yaw_rad, b.arc_rad);
    return this->bounces(b.position_m, [&](Vec2<T> d) { return squared_norm(d) <= range2 && arc.contains(d); }, p, fn);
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
        } else if (hearing_model == HearingModel::kBeam && !(beacons_[i].beam_r0_m > T(0))) {
          why = "beacon beam_r0_m: must be > 0";
        }
      }
    }
    if (!why && hearing_model == HearingModel::kBeam &&
        !(beam_constants.k_a >= T(0) && beam_constants.floor_db <= T(0) && beam_constants.absorption_db_m >= T(0))) {
      why = "beam: k_a and absorption_db_m must be >= 0, floor_db <= 0";
    }
    if (error) *error = why;
    return why == nullptr;
  }

 private:
  // cos(β − ψ_i) of the receiver axis ψ_i nearest the bearing β of v (|v| = d) from b's yaw:
  // the gain only falls off axis, so that receiver is the best. The nearest is one of the two
  // axes about β, or an end of the row (across the gap behind it).
  static T best_receiver_cos(const BeaconSite<T>& b, Vec2<T> v, T d) {
    T bearing = d > T(0) ? math::atan2(v.y, v.x) - b.yaw_rad : T(0);
    while (bearing > kPi<T>) bearing -= T(2) * kPi<T>;
    while (bearing < -kPi<T>) bearing += T(2) * kPi<T>;
    const int n = b.transducers > 1 ? b.transducers : 1;
    const T step = kPi<T> / T(8), middle = T(n - 1) / T(2);  // 22.5°
    const T u = bearing / step + middle;
    const int below = u < T(0) ? -1 : static_cast<int>(u);
    const int candidates[4] = {below, below + 1, 0, n - 1};
    T best = T(-1);
    for (int i : candidates) {
      if (i < 0 || i >= n) continue;
      const T c = math::cos(bearing - (T(i) - middle) * step);
      if (c > best) best = c;
    }
    return best;
  }

  // The cosine of an angle θ off axis (cos_theta = cos θ, θ in [0, π]) moved by `by` towards
  // the axis (by > 0) or away from it, kept in [0, π]; c, s: cos and sin of `by`.
  static T turned(T cos_theta, T by, T c, T s) {
    if (by > T(0) && cos_theta >= c) return T(1);
    if (by < T(0) && cos_theta <= -c) return T(-1);
    const T c2 = cos_theta * cos_theta;
    return cos_theta * c + (c2 < T(1) ? math::sqrt(T(1) - c2) : T(0)) * s;
  }

  BeaconSite<T> beacons_[L::kMaxBeacons];
  int beacon_count_ = 0;
};

}  // namespace sappo::core
