// SAPPO localization core: the deployment a Localizer works in.
//
// Everything the core knows about the house: each beacon's numeric id, position, height, arc,
// vertical cone and latency; the room polygons, the open openings through their walls and the
// furniture tall enough to block a ray (to tell a fix from its mirror image and an echo from a
// direct reading: hears() is SPEC §3's definition); the robot's emitter ring and the beacons'
// receiver arrays. Capacities are compile-time (Limits), storage is
// inside the object. The robot fills it from sappo_deployment.h (its sappo_deployment::load()),
// the `sappo` tool from a plan (sappo/firmware_config/deployment.hpp); both number beacons and
// rooms in the plan's order.
#pragma once


#include "sappo/core/apothem.hpp"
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
class Deployment {
 public:
  RingGeometry<T> ring;        // the robot's emitters
  ReceiverArray<T> receivers;  // every beacon's receivers
  T emitter_z_m = T(1.45);     // height of the robot's ring
  T emitter_cone_rad = kPi<T> / T(6);  // full vertical cone of the ring's emitters
  T emitter_tilt_rad = T(0);           // their axis above horizontal
  T robot_radius_m = T(0);             // the robot's centre keeps this far from walls and furniture

  void clear() {
    beacon_count_ = 0;
    room_count_ = 0;
    vertex_count_ = 0;
    opening_count_ = 0;
    obstacle_count_ = 0;
    obstacle_vertex_count_ = 0;
  }

  // An open opening: where a room's boundary lets sound through (a doorway's segment, and the
  // far side of its passage through a thick wall).
  bool add_opening(Vec2<T> a, Vec2<T> b, const char** error = nullptr) {
    const char* why = opening_count_ >= L::kMaxOpenings ? "add_opening: Limits::kMaxOpenings reached" : nullptr;
    if (error) *error = why;
    if (why) return false;
    openings_[opening_count_++] = {a, b};
    return true;
  }

  // An obstacle footprint (either orientation) and its height above the floor.
  template <class VertexAt>
  bool add_obstacle_with(int count, VertexAt vertex_at, T height_m, const char** error = nullptr) {
    const char* why = nullptr;
    if (obstacle_count_ >= L::kMaxObstacles) why = "add_obstacle: Limits::kMaxObstacles reached";
    else if (count < 3) why = "add_obstacle: a footprint needs 3 or more vertices";
    else if (obstacle_vertex_count_ + count > L::kMaxObstacleVertices) why = "add_obstacle: Limits::kMaxObstacleVertices reached";
    if (error) *error = why;
    if (why) return false;
    Obstacle& o = obstacles_[obstacle_count_++];
    o.first = obstacle_vertex_count_;
    o.count = count;
    o.height_m = height_m;
    o.box = Box2<T>();
    for (int i = 0; i < count; ++i) {
      const Vec2<T> v = vertex_at(i);
      obstacle_vertices_[obstacle_vertex_count_++] = v;
      o.box.extend(v);
    }
    return true;
  }

  int opening_count() const { return opening_count_; }
  int obstacle_count() const { return obstacle_count_; }

  // SPEC §3, "beacon b hears p": within its slant range, its arc, both vertical cones, and in
  // line of sight: the path crosses no room boundary except through an opening, and passes
  // over no obstacle whose top is above the ray there (the ray falls linearly from the
  // beacon's height to the emitter's). A beacon within a centimetre of a wall hangs on it
  // and sees from it (sight_origin). Without rooms every path is clear of walls.
  //
  // `slack` widens (> 0) or narrows (< 0) the range, arc and cone limits, in metres and, for
  // the angles, radians: near a limit a noisy position may fall on either side of it.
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
    if (squared_norm(p - b.position_m) <= T(0)) return true;
    const Vec2<T> facing = unit_vector(b.yaw_rad);
    const Vec2<T> from = sight_origin(b.position_m, facing);
    const Vec2<T> d = p - from;
    for (int r = 0; r < room_count_; ++r) {
      const Vec2<T>* v = vertices_ + rooms_[r].first;
      // Which way a ray crosses this room's edges into the beacon's room: to their inner side
      // for its own room, to their outer side for the others'.
      const T into = r == b.room ? rooms_[r].turn : -rooms_[r].turn;
      for (int i = 0, n = rooms_[r].count; i < n; ++i) {
        const Vec2<T> a = v[i], e = v[i + 1 < n ? i + 1 : 0];
        T t;
        if (!crosses(from, d, a, e, &t) || t <= T(0)) continue;
        // The rays start on the wall the beacon hangs on (sight_origin); a ray that still
        // crosses a wall within kHang_m of the beacon into its room crosses the neighbour's
        // copy of that wall, which the header's millimetres put a fraction of a millimetre
        // in front of its own: it does not block.
        const T side = b.room >= 0 ? into : (cross(e - a, facing) > T(0) ? T(1) : T(-1));
        if (side * cross(e - a, d) > T(0) && norm(closest_on_segment(b.position_m, a, e) - b.position_m) <= kHang_m) {
          continue;
        }
        if (!through_opening(from + t * d)) return false;
      }
    }
    for (int o = 0; o < obstacle_count_; ++o) {
      if (blocks(obstacles_[o], from, p, b.z_m)) return false;
    }
    return true;
  }

  // The first-order wall bounces of a burst from p to beacon `beacon` (image sources): for
  // every room boundary that is not an open opening, with p and the beacon on its inner side,
  // the image of p across it seen inside the beacon's arc, within its slant range, the bounce
  // on the wall and both legs clear of the other walls, fn(unfolded horizontal length, centre
  // to centre). Furniture is not looked at: a bounce it blocks counts as possible. A wall two
  // rooms share is visited once per room. Returns how many bounces fn was given.
  template <class Fn>
  int for_each_bounce(int beacon, Vec2<T> p, Fn fn) const {
    const BeaconSite<T>& b = beacons_[beacon];
    const T dz = b.z_m - emitter_z_m;
    const T range2 = b.range_m * b.range_m - dz * dz;
    const ArcTest<T> arc(b.yaw_rad, b.arc_rad);
    int count = 0;
    for (int r = 0; r < room_count_; ++r) {
      const Vec2<T>* v = vertices_ + rooms_[r].first;
      for (int i = 0, n = rooms_[r].count; i < n; ++i) {
        const Vec2<T> a = v[i], s = v[i + 1 < n ? i + 1 : 0] - a;
        const T len2 = squared_norm(s);
        if (len2 < T(4e-4)) continue;
        const T sp = cross(s, p - a), sb = cross(s, b.position_m - a);
        if (!(sp * sb > T(0))) continue;  // a mirror needs both on the same side
        const Vec2<T> image = p - (T(2) * sp / len2) * Vec2<T>{-s.y, s.x};
        const Vec2<T> d = image - b.position_m;
        const T h2 = squared_norm(d);
        if (h2 > range2 || !arc.contains(d)) continue;
        // The bounce: where beacon → image meets the wall, inside it (1 cm from its ends).
        const T t = sb / (sb - cross(s, image - a));
        const Vec2<T> q = b.position_m + t * d;
        const T len = math::sqrt(len2);
        const T along = dot(q - a, s) / len;
        if (along < T(0.01) || along > len - T(0.01) || through_opening(q)) continue;
        if (!walls_clear(b.position_m, q, T(0.0101)) || !walls_clear(p, q, T(0))) continue;
        fn(math::sqrt(h2));
        ++count;
      }
    }
    return count;
  }

  // SPEC §3's navigable region: p at least robot_radius_m − tolerance from every wall (a room
  // boundary not covered by an open opening) and outside every obstacle footprint by as much.
  // Rooms are the caller's business (room_at).
  bool navigable(Vec2<T> p, T tolerance) const {
    const T clearance = robot_radius_m - tolerance;
    const T c2 = clearance > T(0) ? clearance * clearance : T(0);
    for (int r = 0; r < room_count_; ++r) {
      Box2<T> near = rooms_[r].box;
      near.min = near.min - Vec2<T>{clearance, clearance};
      near.max = near.max + Vec2<T>{clearance, clearance};
      if (!near.contains(p)) continue;
      const Vec2<T>* v = vertices_ + rooms_[r].first;
      for (int i = 0, n = rooms_[r].count; i < n; ++i) {
        const Vec2<T> q = closest_on_segment(p, v[i], v[i + 1 < n ? i + 1 : 0]);
        if (squared_norm(p - q) < c2 && !through_opening(q)) return false;
      }
    }
    for (int o = 0; o < obstacle_count_; ++o) {
      const Obstacle& ob = obstacles_[o];
      Box2<T> near = ob.box;
      near.min = near.min - Vec2<T>{clearance, clearance};
      near.max = near.max + Vec2<T>{clearance, clearance};
      if (!near.contains(p)) continue;
      const Vec2<T>* v = obstacle_vertices_ + ob.first;
      if (inside_polygon(v, ob.count, p)) return false;
      for (int i = 0; i < ob.count; ++i) {
        if (squared_norm(p - closest_on_segment(p, v[i], v[i + 1 < ob.count ? i + 1 : 0])) < c2) return false;
      }
    }
    return true;
  }

  // Whether every path between two points of room r stays inside it and over no obstacle:
  // a convex room no obstacle footprint reaches into. (For the core's shortcuts.)
  bool room_is_open(int r) const {
    const Vec2<T>* v = vertices_ + rooms_[r].first;
    const int n = rooms_[r].count;
    int sign = 0;
    for (int i = 0; i < n; ++i) {
      const T c = cross(v[(i + 1) % n] - v[i], v[(i + 2) % n] - v[(i + 1) % n]);
      const int s_i = c > T(0) ? 1 : (c < T(0) ? -1 : 0);
      if (s_i == 0) continue;
      if (sign == 0) sign = s_i;
      if (s_i != sign) return false;
    }
    for (int o = 0; o < obstacle_count_; ++o) {
      if (obstacles_[o].box.overlaps(rooms_[r].box)) return false;
    }
    return true;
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

  // Appends a room polygon (either orientation, no repeated closing vertex).
  bool add_room(const Vec2<T>* vertices, int count, const char** error = nullptr) {
    return add_room_with(count, [vertices](int i) { return vertices[i]; }, error);
  }

  // The same with vertex i given by vertex_at(i), e.g. converted from a table on the fly, so
  // that no buffer is needed.
  template <class VertexAt>
  bool add_room_with(int count, VertexAt vertex_at, const char** error = nullptr) {
    const char* why = nullptr;
    if (room_count_ >= L::kMaxRooms) why = "add_room: Limits::kMaxRooms reached";
    else if (count < 3) why = "add_room: a polygon needs 3 or more vertices";
    else if (vertex_count_ + count > L::kMaxVertices) why = "add_room: Limits::kMaxVertices reached";
    if (error) *error = why;
    if (why) return false;
    Room& room = rooms_[room_count_++];
    room.first = vertex_count_;
    room.count = count;
    room.box = Box2<T>();
    T twice_area = T(0);
    Vec2<T> previous = vertex_at(count - 1);
    for (int i = 0; i < count; ++i) {
      const Vec2<T> v = vertex_at(i);
      vertices_[vertex_count_++] = v;
      room.box.extend(v);
      twice_area += cross(previous, v);
      previous = v;
    }
    room.turn = twice_area >= T(0) ? T(1) : T(-1);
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

  int room_count() const { return room_count_; }
  int obstacle_vertex_count() const { return obstacle_vertex_count_; }
  int room_vertex_count(int room) const { return rooms_[room].count; }
  const Vec2<T>* room_vertices(int room) const { return vertices_ + rooms_[room].first; }

  // Index of the room containing p, or -1; `hint` (e.g. the last fix's room) is tried first.
  int room_at(Vec2<T> p, int hint = -1) const {
    if (hint >= 0 && hint < room_count_ && in_room(hint, p)) return hint;
    for (int r = 0; r < room_count_; ++r) {
      if (r != hint && in_room(r, p)) return r;
    }
    return -1;
  }

  // Checks the ring, the receivers, the height and every beacon's room index.
  bool IsValid(const char** error) const {
    const char* why = nullptr;
    ring.IsValid(&why);
    if (!why) receivers.IsValid(&why);
    if (!why && !(emitter_z_m >= T(0) && emitter_z_m <= T(10))) why = "emitter_z_m: must be in [0, 10]";
    if (!why && beacon_count_ == 0) why = "no beacons";
    if (!why) {
      for (int i = 0; i < beacon_count_ && !why; ++i) {
        if (beacons_[i].room < -1 || beacons_[i].room >= room_count_) {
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
  struct Room {
    int first = 0;
    int count = 0;
    T turn = T(1);  // +1 counter-clockwise (inside on the left of each edge), −1 clockwise
    Box2<T> box;
  };
  struct Opening {
    Vec2<T> a, b;
  };
  struct Obstacle {
    int first = 0;
    int count = 0;
    T height_m = T(0);
    Box2<T> box;
  };

  // How near a wall or a corner a beacon hangs on it: SPEC §5's centimetre, and the header's
  // rounding to millimetres.
  static constexpr T kHang_m = T(0.011);

  // Where a beacon's rays start for walls and furniture, as the host's Scene::sight_origin: on the wall it
  // hangs on, in the corner when it hangs there, a tenth of a millimetre towards its facing.
  // So a beacon hanging just behind its wall sees along it, one in a reflex corner sees round
  // it, and the edge of an arc laid along a wall stays inside.
  Vec2<T> sight_origin(Vec2<T> position, Vec2<T> facing) const {
    T corner = kHang_m, wall = kHang_m;
    bool at_corner = false, on_wall = false;
    Vec2<T> at = position;
    for (int r = 0; r < room_count_; ++r) {
      const Vec2<T>* v = vertices_ + rooms_[r].first;
      for (int i = 0, n = rooms_[r].count; i < n; ++i) {
        const T to_vertex = norm(v[i] - position);
        if (to_vertex <= corner) {
          corner = to_vertex;
          at_corner = true;
          at = v[i];
        }
        if (at_corner) continue;
        const Vec2<T> q = closest_on_segment(position, v[i], v[i + 1 < n ? i + 1 : 0]);
        const T to_wall = norm(q - position);
        if (to_wall <= wall) {
          wall = to_wall;
          on_wall = true;
          at = q;
        }
      }
    }
    return at_corner || on_wall ? at + T(1e-4) * facing : position;
  }

  static Vec2<T> closest_on_segment(Vec2<T> p, Vec2<T> a, Vec2<T> b) {
    const Vec2<T> s = b - a;
    const T len2 = squared_norm(s);
    T t = len2 > T(0) ? dot(p - a, s) / len2 : T(0);
    t = t < T(0) ? T(0) : (t > T(1) ? T(1) : t);
    return a + t * s;
  }

  // Whether the ray from o along d (parameter t in [0, 1]) crosses segment a→e, and where.
  // Parallel segments never count: a grazing ray is not blocked.
  static bool crosses(Vec2<T> o, Vec2<T> d, Vec2<T> a, Vec2<T> e, T* t) {
    const Vec2<T> s = e - a;
    const T den = cross(d, s);
    if (den == T(0)) return false;
    const T u = cross(a - o, d) / den;
    *t = cross(a - o, s) / den;
    return *t >= T(0) && *t <= T(1) && u >= T(0) && u <= T(1);
  }

  // Whether the leg from `from` to q, a point on a wall, crosses no other wall but through an
  // open opening: the first `skip_m` of it (a beacon's own wall) and the last millimetre (the
  // wall at q) do not count.
  bool walls_clear(Vec2<T> from, Vec2<T> q, T skip_m) const {
    const Vec2<T> d = q - from;
    const T length = norm(d);
    if (length <= T(1e-3)) return true;
    const T lo = skip_m / length, hi = T(1) - T(1e-3) / length;
    for (int r = 0; r < room_count_; ++r) {
      const Vec2<T>* v = vertices_ + rooms_[r].first;
      for (int i = 0, n = rooms_[r].count; i < n; ++i) {
        T t;
        if (!crosses(from, d, v[i], v[i + 1 < n ? i + 1 : 0], &t) || t <= lo || t >= hi) continue;
        if (!through_opening(from + t * d)) return false;
      }
    }
    return true;
  }

  // A point on a wall lets sound through when it lies on an open opening (within 1 cm).
  bool through_opening(Vec2<T> q) const {
    for (int i = 0; i < opening_count_; ++i) {
      const Vec2<T> a = openings_[i].a, s = openings_[i].b - a;
      const T len2 = squared_norm(s);
      if (len2 <= T(0)) continue;
      T t = dot(q - a, s) / len2;
      if (t < T(0) || t > T(1)) continue;
      if (squared_norm(q - (a + t * s)) <= T(1e-4)) return true;
    }
    return false;
  }

  // SPEC §3's height rule for one obstacle on the path b → p, but for its first kHang_m: the
  // beacon's own body, where furniture beside it (or a neighbour's, the header's millimetres
  // through the shared wall) would otherwise shade half its arc by a sliver.
  bool blocks(const Obstacle& o, Vec2<T> b, Vec2<T> p, T zb) const {
    const T ze = emitter_z_m;
    if (o.height_m <= (zb < ze ? zb : ze)) return false;  // lower than both ends
    Box2<T> path;
    path.extend(b);
    path.extend(p);
    if (!o.box.overlaps(path)) return false;
    // Cut the path where it crosses the footprint's edges; the pieces whose middle is inside
    // pass over it (touching a corner or running along an edge does not).
    const Vec2<T> d = p - b;
    const Vec2<T>* v = obstacle_vertices_ + o.first;
    T cuts[2 + 2 * 32];
    int n = 0;
    cuts[n++] = T(0);
    cuts[n++] = T(1);
    for (int i = 0; i < o.count && n < 2 + 2 * 32; ++i) {
      T t;
      if (crosses(b, d, v[i], v[i + 1 < o.count ? i + 1 : 0], &t) && t > T(0) && t < T(1)) cuts[n++] = t;
    }
    for (int i = 1; i < n; ++i) {  // insertion sort: a handful of values
      const T x = cuts[i];
      int j = i - 1;
      while (j >= 0 && cuts[j] > x) {
        cuts[j + 1] = cuts[j];
        --j;
      }
      cuts[j + 1] = x;
    }
    const T length = norm(d);
    const T t_skip = length > T(0) ? kHang_m / length : T(1);
    T t_min = T(2), t_max = T(-1);
    for (int i = 0; i + 1 < n; ++i) {
      if (cuts[i + 1] - cuts[i] <= T(1e-9) || cuts[i + 1] <= t_skip) continue;
      const Vec2<T> mid = b + ((cuts[i] + cuts[i + 1]) / T(2)) * d;
      if (inside_polygon(v, o.count, mid)) {
        const T from = cuts[i] > t_skip ? cuts[i] : t_skip;
        if (from < t_min) t_min = from;
        if (cuts[i + 1] > t_max) t_max = cuts[i + 1];
      }
    }
    if (t_max < T(0)) return false;
    // The ray's height is linear in t: its lowest point over the footprint is at an end.
    const T z0 = zb + (ze - zb) * t_min, z1 = zb + (ze - zb) * t_max;
    return o.height_m > (z0 < z1 ? z0 : z1);
  }
  bool in_room(int r, Vec2<T> p) const {
    return rooms_[r].box.contains(p) && inside_polygon(vertices_ + rooms_[r].first, rooms_[r].count, p);
  }

  BeaconSite<T> beacons_[L::kMaxBeacons];
  Room rooms_[L::kMaxRooms];
  Vec2<T> vertices_[L::kMaxVertices];
  Opening openings_[L::kMaxOpenings];
  Obstacle obstacles_[L::kMaxObstacles];
  Vec2<T> obstacle_vertices_[L::kMaxObstacleVertices];
  int beacon_count_ = 0;
  int room_count_ = 0;
  int vertex_count_ = 0;
  int opening_count_ = 0;
  int obstacle_count_ = 0;
  int obstacle_vertex_count_ = 0;
};

}  // namespace sappo::core
