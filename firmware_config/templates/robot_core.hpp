
/* ---- C++: the localization core over these tables (not on AVR) --------------------------- */
#if defined(__cplusplus) && !defined(__AVR__)
#include "sappo/core/deployment.hpp"
#include "sappo/core/localizer.hpp"
#include "sappo/core/tables.hpp"
#if SAPPO_CORE_API_VERSION != 4
#error "sappo_deployment.h was written for core API 4: use the sappo/core/ written beside it"
#endif

namespace sappo_deployment {

using Limits = sappo::core::Limits<SAPPO_DEPLOYMENT_BEACONS, SAPPO_DEPLOYMENT_ROOMS,
                                   SAPPO_DEPLOYMENT_VERTICES, SAPPO_DEPLOYMENT_BEACONS, 8,
                                   SAPPO_DEPLOYMENT_OPENINGS_CAPACITY, SAPPO_DEPLOYMENT_OBSTACLES_CAPACITY,
                                   SAPPO_DEPLOYMENT_OBSTACLE_VERTICES_CAPACITY>;
template <class T> using Deployment = sappo::core::Deployment<T, Limits>;
template <class T> using Localizer = sappo::core::Localizer<T, Limits>;
template <class T> using Fix = sappo::core::Fix<T, Limits>;

// The tables above as the core's table source (sappo/core/tables.hpp): load() reads them with
// the very function the sappo tool reads the plan's integers with.
struct Tables {
  sappo::core::TableRobot robot() const {
    return {SAPPO_EMITTER_Z_MM, SAPPO_RING_SIDES, SAPPO_RING_SIDE_UM, SAPPO_RING_GAP_UM,
            SAPPO_RECEIVER_FACES_PER_TURN, SAPPO_RECEIVER_SIDE_UM, SAPPO_ROBOT_RADIUS_MM,
            SAPPO_EMITTER_CONE_CDEG, SAPPO_EMITTER_TILT_CDEG, SAPPO_HEARING_MODEL, SAPPO_BEAM_KA_MICRO,
            SAPPO_BEAM_FLOOR_MDB, SAPPO_BEAM_ABSORPTION_UDB_M};
  }
  int openings() const { return SAPPO_DEPLOYMENT_OPENINGS; }
  const int32_t* opening_mm(int i) const { return sappo_openings_mm[i]; }
  int obstacles() const { return SAPPO_DEPLOYMENT_OBSTACLES; }
  sappo::core::TableObstacle obstacle(int k) const {
    const sappo_obstacle_t& o = sappo_obstacles[k];
    return {{o.vertex_count, sappo_obstacle_vertices_mm[o.first_vertex]}, o.height_mm, o.base_mm};
  }
  int rooms() const { return SAPPO_DEPLOYMENT_ROOMS; }
  sappo::core::TablePolygon room(int r) const {
    return {sappo_rooms[r].vertex_count, sappo_room_vertices_mm[sappo_rooms[r].first_vertex]};
  }
  int beacons() const { return SAPPO_DEPLOYMENT_BEACONS; }
  sappo::core::TableBeacon beacon(int i) const {
    const sappo_beacon_t& b = sappo_beacons[i];
    return {b.id, b.room, b.transducers, b.x_mm, b.y_mm, b.z_mm, b.yaw_cdeg, b.arc_cdeg, b.range_mm,
            b.latency_us, b.cone_cdeg, b.tilt_cdeg, b.beam_r0_um};
  }
};

// Fills *out from the tables, in their order (beacon index i has radio id sappo_beacons[i].id).
template <class T>
inline bool load(Deployment<T>* out, const char** error = nullptr) {
  sappo::core::TableError why;
  if (sappo::core::load_tables(Tables{}, out, &why)) return true;
  if (error) *error = why.why;
  return false;
}

// Localizer options for this house: the plan's timing noise at its temperature and humidity,
// its HDOP limit (a fix above it is kPoorGeometry, as the planner counts it unlocalizable)
// and the filter `sappo firmware --filter` chose.
template <class T>
inline sappo::core::LocalizerOptions<T> options() {
  sappo::core::LocalizerOptions<T> o = sappo::core::table_options<T>(
      {SAPPO_TEMPERATURE_CDEGC, SAPPO_HUMIDITY_PERMILLE, SAPPO_SIGMA_TOF_NS, SAPPO_HDOP_MAX_MILLI});
  o.filter = static_cast<sappo::core::RangeFilter>(SAPPO_FILTER);
  o.set_motion_max_sigma(T(SAPPO_MOTION_MAX_SIGMA_UM) * T(1e-6));
  o.motion_late_share = T(SAPPO_MOTION_LATE_SHARE_PPM) * T(1e-6);
  return o;
}

// How long after a burst the next may go, called after update() for that burst's cycle, whose
// replies were all in `ready_s` after it: SAPPO_MIN_CYCLE_MS (the echo wait), or with
// SAPPO_QUIET_CYCLE as soon as no wall bounce of the last bursts can beat a direct path, and
// SAPPO_MIN_CYCLE_MS at the latest (Localizer::quiet_delay_s).
// (Any capacities: a zoned house's ZoneLocalizer, robot_zones.hpp, uses it too.)
template <class T, class L>
inline T next_burst_delay_s(sappo::core::Localizer<T, L>& localizer, T ready_s, T temperature_c) {
  const T latest = T(SAPPO_MIN_CYCLE_MS) / T(1000);
#if SAPPO_QUIET_CYCLE
  return localizer.quiet_delay_s(ready_s, latest, temperature_c);
#else
  (void)localizer;
  (void)ready_s;
  (void)temperature_c;
  return latest;
#endif
}

}  // namespace sappo_deployment
#endif
