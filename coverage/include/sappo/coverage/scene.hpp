// A floor plan prepared for coverage queries: walls merged into an exact arrangement,
// navigable regions, obstacles. Building a Scene is the expensive part; queries are cheap and
// may run from several threads. Copies share the prepared data.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "sappo/coverage/hearing.hpp"
#include "sappo/geometry/floorplan.hpp"
#include "sappo/geometry/region.hpp"

namespace sappo::coverage {

using geometry::FloorPlan;
using geometry::Region;
using geometry::Segment;

class Scene {
 public:
  explicit Scene(FloorPlan plan);

  const FloorPlan& plan() const;
  const SystemParams& system() const { return plan().system; }
  std::size_t room_count() const { return plan().rooms.size(); }
  const Region& room_region(std::size_t room) const;
  const Region& navigable(std::size_t room) const;
  const std::vector<Segment>& walls() const;
  const geometry::Box& bounds() const;  // of all rooms

  // The region visible from the beacon through walls and open openings (line of sight to
  // walls only, SPEC §3 condition 4 without obstacles).
  Region visibility(const Beacon& beacon) const;

  // Where an obstacle blocks the ray from the beacon to the emitter (SPEC §3 condition 4,
  // the 3D height rule): nothing for obstacles lower than both ends, a bounded shadow for
  // one between them, a full shadow for one above both.
  Region obstacle_shadows(const Beacon& beacon, const geometry::Box& within) const;

  // Exactly where the beacon hears the robot: all four conditions of SPEC §3, arcs
  // approximated by equal-area chords of at most kArcStep_rad.
  Region covered_region(const Beacon& beacon) const;

  // The same predicate evaluated directly at one point by ray casting, straight from the
  // definition: the reference the exact regions are tested against, and the simulator's model.
  bool hears(const Beacon& beacon, Vec2 p) const;

  // Where the beacon's rays start for line of sight (walls and furniture): a beacon within
  // 1 cm of a wall hangs on it (SPEC §5), so its rays start on the wall (in the corner when as
  // near a wall's end), kSightNudge_m towards its facing; elsewhere its position.
  Vec2 sight_origin(const Beacon& beacon) const;
  static constexpr double kSightNudge_m = 1e-4;

  // Whether the straight path between two points crosses a wall (ignoring the first
  // `skip_m` metres from `from`, where a beacon touches its own wall).
  bool wall_between(Vec2 from, Vec2 to, double skip_m = 1e-7) const;

  // Whether the straight 3D ray from `from` at height z_from to `to` at height z_to passes
  // below the top of a piece of furniture while over its footprint (SPEC §3's height rule for
  // any ray: the direct one, or one leg of a wall reflection).
  // The first `skip_m` of the path do not count (a beacon's own body: kBody_m).
  bool obstacle_between(Vec2 from, double z_from, Vec2 to, double z_to, double skip_m = 0.0) const;

  // A beacon's body: furniture over the first kBody_m of its rays does not block them. Flush
  // beside it, a bookcase would otherwise shade half its arc by a sliver, and furniture the
  // robot header's millimetres push through a shared wall would deafen it. The robot's core
  // uses the same length (Deployment::kHang_m).
  static constexpr double kBody_m = 0.011;

  // Largest angle between chord vertices on an arc of a covered region: 0.5° keeps the
  // relative area error of regions cut by walls far below 1e-4 (whole arcs are exact).
  static constexpr double kArcStep_rad = 0.5 * geometry::kPi / 180.0;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

}  // namespace sappo::coverage
