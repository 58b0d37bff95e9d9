// SAPPO localization core: the floor plan a Deployment stands in, and its line of sight.
//
// The room polygons, the open openings through their walls and the furniture tall enough to
// block a ray, with the geometry the hearing model asks of them (SPEC §3): whether a ray
// from a beacon is clear of walls and furniture, the first-order wall bounces of a burst,
// and the navigable region. Capacities are compile-time (Limits), storage is inside the
// object. Deployment (deployment.hpp) adds the beacons, the arrays and the hearing rule.
#pragma once

#include "sappo/core/geometry.hpp"
#include "sappo/core/scalar.hpp"

namespace sappo::core {

template <class T, class L>
class FloorPlan {
 public:
  void clear() {
    room_count_ = 0;
    vertex_count_ = 0;
    opening_count_ = 0;
    obstacle_count_ = 0;
    obstacle_vertex_count_ = 0;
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

  // An open opening: where a room's boundary lets sound through (a doorway's segment, and the
  // far side of its passage through a thick wall).
  bool add_opening(Vec2<T> a, Vec2<T> b, const char** error = nullptr) {
    const char* why = opening_count_ >= L::kMaxOpenings ? "add_opening: Limits::kMaxOpenings reached" : nullptr;
    if (error) *error = why;
    if (why) return false;
    openings_[opening_count_++] = {a, b};
    return true;
  }

  // An obstacle footprint (either orientation) standing on the floor up to height_m.
  template <class VertexAt>
  bool add_obstacle_with(int count, VertexAt vertex_at, T height_m, const char** error = nullptr) {
    return add_obstacle_with(count, vertex_at, height_m, T(0), error);
  }
  // The same from base_m up to height_m: a wall cabinet, a shelf, a pendant lamp.
  template <class VertexAt>
  bool add_obstacle_with(int count, VertexAt vertex_at, T height_m, T base_m, const char** error = nullptr) {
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
    o.base_m = base_m;
    o.box = Box2<T>();
    for (int i = 0; i < count; ++i) {
      const Vec2<T> v = vertex_at(i);
      obstacle_vertices_[obstacle_vertex_count_++] = v;
      o.box.extend(v);
    }
    return true;
  }

  int room_count() const { return room_count_; }
  int room_vertex_count(int room) const { return rooms_[room].count; }
  const Vec2<T>* room_vertices(int room) const { return vertices_ + rooms_[room].first; }
  int opening_count() const { return opening_count_; }
  int obstacle_count() const { return obstacle_count_; }
  int obstacle_vertex_count() const { return obstacle_vertex_count_; }

  // Index of the room containing p, or -1; `hint` (e.g. the last fix's room) is tried first.
  int room_at(Vec2<T> p, int hint = -1) const {
    if (hint >= 0 && hint < room_count_ && in_room(hint, p)) return hint;
    for (int r = 0; r < room_count_; ++r) {
      if (r != hint && in_room(r, p)) return r;
    }
    return -1;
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

 protected:
  // How near a wall or a corner a beacon hangs on it: SPEC §5's centimetre, and the header's
  // rounding to millimetres.
  static constexpr T kHang_m = T(0.011);

  // SPEC §3's line of sight from a beacon at `beacon` (facing `facing`, mounted in room
  // `beacon_room`, -1 for none, at height zb) to a robot at p whose ring is at height ze:
  // walls (room boundaries but for open openings) and the obstacles' height rule.
  bool sight_clear(Vec2<T> beacon, Vec2<T> facing, int beacon_room, T zb, T ze, Vec2<T> p) const {
    if (squared_norm(p - beacon) <= T(0)) return true;
    const Vec2<T> from = sight_origin(beacon, facing);
    const Vec2<T> d = p - from;
    for (int r = 0; r < room_count_; ++r) {
      const Vec2<T>* v = vertices_ + rooms_[r].first;
      // Which way a ray crosses this room's edges into the beacon's room: to their inner side
      // for its own room, to their outer side for the others'.
      const T into = r == beacon_room ? rooms_[r].turn : -rooms_[r].turn;
      for (int i = 0, n = rooms_[r].count; i < n; ++i) {
        const Vec2<T> a = v[i], e = v[i + 1 < n ? i + 1 : 0];
        T t;
        if (!crosses(from, d, a, e, &t) || t <= T(0)) continue;
        // The rays start on the wall the beacon hangs on (sight_origin); a ray that still
        // crosses a wall within kHang_m of the beacon into its room crosses the neighbour's
        // copy of that wall, which the header's millimetres put a fraction of a millimetre
        // in front of its own: it does not block.
        const T side = beacon_room >= 0 ? into : (cross(e - a, facing) > T(0) ? T(1) : T(-1));
        if (side * cross(e - a, d) > T(0) && norm(closest_on_segment(beacon, a, e) - beacon) <= kHang_m) continue;
        if (!through_opening(from + t * d)) return false;
      }
    }
    for (int o = 0; o < obstacle_count_; ++o) {
      if (blocks(obstacles_[o], from, p, zb, ze)) return false;
    }
    return true;
  }

  // The first-order wall bounces from p to a beacon at `beacon` (image sources): for every
  // room boundary that is not an open opening, with p and the beacon on its inner side, the
  // image of p across it that the beacon would hear, seen(image − beacon) (the hearing model
  // before sight: within range and arc, or the beam's margin), the bounce on the wall and both
  // legs clear of the other walls, fn(unfolded horizontal length).
  // Furniture is not looked at: a bounce it blocks counts as possible. A wall two rooms share
  // is visited once per room. Returns how many bounces fn was given.
  template <class Seen, class Fn>
  int bounces(Vec2<T> beacon, Seen seen, Vec2<T> p, Fn fn) const {
    int count = 0;
    for (int r = 0; r < room_count_; ++r) {
      const Vec2<T>* v = vertices_ + rooms_[r].first;
      for (int i = 0, n = rooms_[r].count; i < n; ++i) {
        const Vec2<T> a = v[i], s = v[i + 1 < n ? i + 1 : 0] - a;
        const T len2 = squared_norm(s);
        if (len2 < T(4e-4)) continue;
        const T sp = cross(s, p - a), sb = cross(s, beacon - a);
        if (!(sp * sb > T(0))) continue;  // a mirror needs both on the same side
        const Vec2<T> image = p - (T(2) * sp / len2) * Vec2<T>{-s.y, s.x};
        const Vec2<T> d = image - beacon;
        const T h2 = squared_norm(d);
        if (!seen(d)) continue;
        // The bounce: where beacon → image meets the wall, inside it (1 cm from its ends).
        const T t = sb / (sb - cross(s, image - a));
        const Vec2<T> q = beacon + t * d;
        const T len = math::sqrt(len2);
        const T along = dot(q - a, s) / len;
        if (along < T(0.01) || along > len - T(0.01) || through_opening(q)) continue;
        if (!walls_clear(beacon, q, T(0.0101)) || !walls_clear(p, q, T(0))) continue;
        fn(math::sqrt(h2));
        ++count;
      }
    }
    return count;
  }

  // p at least `clearance` from every wall (a room boundary not covered by an open opening)
  // and outside every obstacle footprint by as much, but for obstacles that hang at or above
  // robot_top (the robot passes under a wall cabinet). Rooms are the caller's business.
  bool keeps_clear(Vec2<T> p, T clearance, T robot_top) const {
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
      if (ob.base_m >= robot_top) continue;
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
    T base_m = T(0);
    Box2<T> box;
  };

  // Where a beacon's rays start for walls and furniture, as the host's Scene::sight_origin:
  // on the wall it hangs on, in the corner when it hangs there, a tenth of a millimetre
  // towards its facing. So a beacon hanging just behind its wall sees along it, one in a
  // reflex corner sees round it, and the edge of an arc laid along a wall stays inside.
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

  // SPEC §3's height rule for one obstacle on the path b → p (the ray falls linearly from zb
  // to ze), but for its first kHang_m: the beacon's own body, where furniture beside it (or a
  // neighbour's, the header's millimetres through the shared wall) would otherwise shade half
  // its arc by a sliver.
  bool blocks(const Obstacle& o, Vec2<T> b, Vec2<T> p, T zb, T ze) const {
    if (o.height_m <= (zb < ze ? zb : ze)) return false;  // lower than both ends
    if (o.base_m >= (zb > ze ? zb : ze)) return false;    // higher than both ends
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
    for (int i = 0; i + 1 < n; ++i) {
      if (cuts[i + 1] - cuts[i] <= T(1e-9) || cuts[i + 1] <= t_skip) continue;
      const Vec2<T> mid = b + ((cuts[i] + cuts[i + 1]) / T(2)) * d;
      if (!inside_polygon(v, o.count, mid)) continue;
      // The ray's height is linear in t: over this piece it spans the heights at its ends, and
      // is blocked where that span meets the obstacle's, open at both ends.
      const T from = cuts[i] > t_skip ? cuts[i] : t_skip;
      const T z0 = zb + (ze - zb) * from, z1 = zb + (ze - zb) * cuts[i + 1];
      const T lo = z0 < z1 ? z0 : z1, hi = z0 < z1 ? z1 : z0;
      if (lo < o.height_m && hi > o.base_m) return true;
    }
    return false;
  }

  bool in_room(int r, Vec2<T> p) const {
    return rooms_[r].box.contains(p) && inside_polygon(vertices_ + rooms_[r].first, rooms_[r].count, p);
  }

  Room rooms_[L::kMaxRooms];
  Vec2<T> vertices_[L::kMaxVertices];
  Opening openings_[L::kMaxOpenings];
  Obstacle obstacles_[L::kMaxObstacles];
  Vec2<T> obstacle_vertices_[L::kMaxObstacleVertices];
  int room_count_ = 0;
  int vertex_count_ = 0;
  int opening_count_ = 0;
  int obstacle_count_ = 0;
  int obstacle_vertex_count_ = 0;
};

}  // namespace sappo::core
