// SAPPO localization core: the deployment a Localizer works in.
//
// Everything the core knows about the house: each beacon's numeric id, position, height, arc
// and latency; the room polygons (to tell a fix from its mirror image); the robot's emitter
// ring and the beacons' receiver arrays. Capacities are compile-time (Limits), storage is
// inside the object. The robot fills it from sappo_deployment.h (its sappo_deployment::load()),
// the `sappo` tool from a plan (sappo/firmware_config/deployment.hpp); both number beacons and
// rooms in the plan's order.
#pragma once


#include "sappo/core/apothem.hpp"
#include "sappo/core/geometry.hpp"
#include "sappo/core/scalar.hpp"

namespace sappo::core {

// Compile-time capacities: beacons, rooms, room vertices in all, readings per cycle, and the
// longest moving-average window.
template <int Beacons, int Rooms, int Vertices, int Readings = Beacons, int Window = 8>
struct Limits {
  static_assert(Beacons >= 1 && Rooms >= 1 && Vertices >= 3 && Readings >= 2 && Window >= 1,
                "capacities too small to localize anything");
  static constexpr int kMaxBeacons = Beacons;
  static constexpr int kMaxRooms = Rooms;
  static constexpr int kMaxVertices = Vertices;
  static constexpr int kMaxReadings = Readings;
  static constexpr int kMaxWindow = Window;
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
};

template <class T, class L = DefaultLimits>
class Deployment {
 public:
  RingGeometry<T> ring;        // the robot's emitters
  ReceiverArray<T> receivers;  // every beacon's receivers
  T emitter_z_m = T(1.45);     // height of the robot's ring

  void clear() {
    beacon_count_ = 0;
    room_count_ = 0;
    vertex_count_ = 0;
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
    for (int i = 0; i < count; ++i) {
      const Vec2<T> v = vertex_at(i);
      vertices_[vertex_count_++] = v;
      room.box.extend(v);
    }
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
    Box2<T> box;
  };
  bool in_room(int r, Vec2<T> p) const {
    return rooms_[r].box.contains(p) && inside_polygon(vertices_ + rooms_[r].first, rooms_[r].count, p);
  }

  BeaconSite<T> beacons_[L::kMaxBeacons];
  Room rooms_[L::kMaxRooms];
  Vec2<T> vertices_[L::kMaxVertices];
  int beacon_count_ = 0;
  int room_count_ = 0;
  int vertex_count_ = 0;
};

}  // namespace sappo::core
