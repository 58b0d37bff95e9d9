// The planner's objective: a room's localizable share for a set of beacons, on a coarse grid
// over the room, with each beacon's hearing mask cached so that an optimiser moving one beacon
// pays for one mask.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <unordered_map>
#include <vector>

#include "sappo/coverage/coverage.hpp"

namespace sappo::planner {

using coverage::Beacon;

enum class Criterion {
  localizable,  // k ≥ 2, unambiguous, HDOP ≤ hdop_max (the default model)
  covered_two,  // k ≥ 2 only: the seed's criterion in its simplified mode
};

struct RoomScore {
  double fraction = 0.0;   // share of navigable cells meeting the criterion
  double quality = 0.0;    // mean over navigable cells of a smooth HDOP credit, in [0, 1]
  double objective = 0.0;  // fraction + quality / (2 · cells): what the optimiser climbs
};

class RoomEvaluator {
 public:
  // The smooth term only breaks ties between layouts of equal share and gives local
  // optimisers a slope on the grid's plateaus: weighted by half a cell, it never outweighs
  // one cell of the share.
  RoomEvaluator(const coverage::Scene& scene, std::size_t room, double cell_m, Criterion criterion);

  RoomScore score(std::span<const Beacon> beacons);
  // The navigable cells the beacon hears, one bit per cell in the evaluator's cell order:
  // |heard(a) ∧ heard(b)| bounds what any layout containing a and b can localize.
  std::vector<std::uint64_t> heard_cells(const Beacon& beacon);
  std::size_t evaluations() const { return evaluations_; }
  std::size_t navigable_cells() const { return nav_cells_.size(); }

 private:
  const coverage::CellMask& mask_of(const Beacon& beacon);

  const coverage::Scene& scene_;
  std::size_t room_;
  Criterion criterion_;
  coverage::GridSpec grid_;
  coverage::CellMask navigable_;
  std::vector<std::uint32_t> nav_cells_;
  std::size_t evaluations_ = 0;
  std::unordered_map<std::size_t, std::vector<std::pair<Beacon, coverage::CellMask>>> cache_;
};

}  // namespace sappo::planner
