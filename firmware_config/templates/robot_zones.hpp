
/* ---- C++: radio zones (docs/firmware.md §4.1): the core holds one zone's table at a time --- */
#if defined(__cplusplus) && !defined(__AVR__)
#if defined(__has_include)
#if __has_include(<new>)
#include <new>
#define SAPPO_HAVE_PLACEMENT_NEW 1
#endif
#endif
#ifndef SAPPO_HAVE_PLACEMENT_NEW
/* No C++ standard library (arm-none-eabi-g++ -nostdinc++): the placement form of new is all
 * the zones need, to start a Localizer on a new zone's table in place. */
inline void* operator new(decltype(sizeof 0), void* where) noexcept { return where; }
#endif

namespace sappo_deployment {

/* The core's capacities for one zone: its table (SAPPO_ZONE_MAX_BEACONS at most), every room. */
using ZoneLimits = sappo::core::Limits<SAPPO_ZONE_MAX_BEACONS, SAPPO_DEPLOYMENT_ROOMS, SAPPO_DEPLOYMENT_VERTICES,
                                       SAPPO_ZONE_MAX_BEACONS, 8, SAPPO_DEPLOYMENT_OPENINGS_CAPACITY,
                                       SAPPO_DEPLOYMENT_OBSTACLES_CAPACITY,
                                       SAPPO_DEPLOYMENT_OBSTACLE_VERTICES_CAPACITY>;
template <class T> using ZoneDeployment = sappo::core::Deployment<T, ZoneLimits>;
template <class T> using ZoneLocalizer = sappo::core::Localizer<T, ZoneLimits>;
template <class T> using ZoneFix = sappo::core::Fix<T, ZoneLimits>;

// Zone z's table as the core's table source: every room, and its members, member k (beacon
// sappo_zone_members[first_member + k]) with radio id k + 1, the id it reports under on the
// zone's channel.
struct ZoneTables : Tables {
  int zone;
  int beacons() const { return sappo_zones[zone].member_count; }
  sappo::core::TableBeacon beacon(int k) const {
    sappo::core::TableBeacon b = Tables::beacon(sappo_zone_members[sappo_zones[zone].first_member + k]);
    b.id = static_cast<uint8_t>(k + 1);
    return b;
  }
};

// Fills *out with zone z's table: index k is member k, radio id k + 1.
template <class T>
inline bool load_zone(ZoneDeployment<T>* out, int zone, const char** error = nullptr) {
  if (zone < 0 || zone >= static_cast<int>(SAPPO_ZONES)) {
    if (error) *error = "load_zone: no such zone";
    return false;
  }
  sappo::core::TableError why;
  ZoneTables tables;
  tables.zone = zone;
  if (sappo::core::load_tables(tables, out, &why)) return true;
  if (error) *error = why.why;
  return false;
}

// The zone a room belongs to, or -1 for no room.
inline int zone_of_room(int room) { return room >= 0 && room < static_cast<int>(SAPPO_DEPLOYMENT_ROOMS) ? sappo_room_zone[room] : -1; }

// The robot's localizer over the zones: it listens to one zone's channel and localizes with
// that zone's table, which holds every beacon that hears its floor and 0.3 m beyond it. A
// usable fix in a room of another zone moves it there (load_zone, a fresh Localizer: its first
// cycle takes its readings at once); the border needs nothing more, since both tables cover
// the floor on either side of it. Lost (no usable fix for SAPPO_ZONE_SEARCH_CYCLES cycles, as
// at power-up), it tries the zones in turn.
template <class T>
class Zones {
 public:
  Zones() = default;
  Zones(const Zones&) = delete;
  Zones& operator=(const Zones&) = delete;
  ~Zones() { stop(); }

  // Listens to zone z from the next burst on. False (and *error) when its tables are refused.
  bool enter(int zone, const sappo::core::LocalizerOptions<T>& options, const char** error = nullptr) {
    stop();
    if (!load_zone(&deployment_, zone, error)) return false;
    options_ = options;
    localizer_ = new (static_cast<void*>(storage_)) ZoneLocalizer<T>(deployment_, options_);
    zone_ = zone;
    lost_cycles_ = 0;
    return true;
  }

  int zone() const { return zone_; }
  // The nRF24L01 channel to listen on for the next burst's reports.
  unsigned channel() const { return zone_ >= 0 ? sappo_zones[zone_].channel : SAPPO_NRF_CHANNEL; }
  const ZoneDeployment<T>& deployment() const { return deployment_; }
  ZoneLocalizer<T>& localizer() { return *localizer_; }
  // A report's beacon index in this zone's table (the reading's beacon), or -1.
  int index_of_id(uint8_t id) const { return deployment_.index_of_id(id); }
  // Its beacon index in sappo_beacons (the house's numbering), or -1.
  int house_index(int index) const {
    return zone_ >= 0 && index >= 0 && index < sappo_zones[zone_].member_count
               ? sappo_zone_members[sappo_zones[zone_].first_member + index]
               : -1;
  }

  // One burst's readings, heard on channel(), indices from index_of_id(). Returns true when
  // the robot is to listen to another zone from the next burst on (channel() says which).
  bool update(const sappo::core::Cycle<T>& cycle, ZoneFix<T>* fix) {
    if (!localizer_) return false;
    localizer_->update(cycle, fix);
    const int next = fix->usable() ? zone_of_room(fix->room) : -1;
    if (fix->usable()) {
      lost_cycles_ = 0;
    } else if (++lost_cycles_ >= static_cast<int>(SAPPO_ZONE_SEARCH_CYCLES)) {
      return enter((zone_ + 1) % static_cast<int>(SAPPO_ZONES), options_);
    }
    if (next >= 0 && next != zone_) return enter(next, options_);
    return false;
  }

 private:
  void stop() {
    if (localizer_) localizer_->~ZoneLocalizer<T>();
    localizer_ = nullptr;
    zone_ = -1;
  }

  ZoneDeployment<T> deployment_;
  sappo::core::LocalizerOptions<T> options_;
  alignas(ZoneLocalizer<T>) unsigned char storage_[sizeof(ZoneLocalizer<T>)];
  ZoneLocalizer<T>* localizer_ = nullptr;
  int zone_ = -1;
  int lost_cycles_ = 0;
};

}  // namespace sappo_deployment
#endif
