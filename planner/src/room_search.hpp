// One room's search for the poses of k beacons (internal header): NLopt's global and local
// stages, seeded with the layouts an installer would try first. NLopt stays in the .cpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "sappo/planner/candidates.hpp"
#include "sappo/planner/evaluator.hpp"
#include "sappo/planner/planner.hpp"

namespace sappo::planner::detail {

// The best distinct points an optimisation has seen, by objective.
class TopPoints {
 public:
  explicit TopPoints(std::size_t capacity) : capacity_(capacity) {}

  void offer(const double* x, std::size_t n, double objective) {
    std::vector<double> p(x, x + n);
    for (auto& [q, f] : points_) {
      double d = 0;
      for (std::size_t i = 0; i < n; ++i) d = std::max(d, std::abs(p[i] - q[i]));
      if (d < 1e-3) {  // the same layout, nudged: keep the better copy
        if (objective > f) {
          q = std::move(p);
          f = objective;
          sort();
        }
        return;
      }
    }
    if (points_.size() == capacity_ && objective <= points_.back().second) return;
    points_.emplace_back(std::move(p), objective);
    sort();
    if (points_.size() > capacity_) points_.pop_back();
  }
  const std::vector<std::pair<std::vector<double>, double>>& points() const { return points_; }

 private:
  void sort() {
    // Ties by coordinates so that the order never depends on arrival.
    std::stable_sort(points_.begin(), points_.end(), [](const auto& a, const auto& b) {
      return a.second != b.second ? a.second > b.second : a.first < b.first;
    });
  }
  std::size_t capacity_;
  std::vector<std::pair<std::vector<double>, double>> points_;
};

// One room's search: decodes optimisation vectors into beacons and scores them.
class RoomSearch {
 public:
  // `spaces` holds one candidate space per allowed arc; `mains_spaces` the same spaces cut to
  // the cable reach of an outlet (some may be empty).
  RoomSearch(const FloorPlan& plan, std::vector<CandidateSpace> spaces, std::vector<CandidateSpace> mains_spaces,
             RoomEvaluator& evaluator, const PlannerOptions& options, std::size_t room)
      : plan_(plan),
        spaces_(std::move(spaces)),
        mains_spaces_(std::move(mains_spaces)),
        evaluator_(evaluator),
        options_(options),
        room_(room),
        per_beacon_(spaces_.size() > 1 ? 3 : 2) {}

  bool can_reach_mains() const {
    return std::any_of(mains_spaces_.begin(), mains_spaces_.end(), [](const auto& s) { return !s.empty(); });
  }

  // Beacons for the vector x: the first `mains` of them on the mains-reachable walls.
  std::vector<coverage::Beacon> decode(const double* x, int k, int mains) const;

  // The layout's score, less a penalty per stacked pair; every point is offered to `top`.
  double objective(const double* x, int k, int mains, TopPoints& top);

  // `fewer`: what the search with one beacon fewer found, if it ran. Its best layouts, each
  // with one more beacon at every anchor, seed this search too: then k beacons never score
  // below the k − 1 found, however the room's walls happen to lie on the search grid.
  TopPoints run(int k, int mains = 0, const TopPoints* fewer = nullptr);

 private:
  const CandidateSpace& space_for(int slot, int mains, double arc_choice) const;

  // Anchors of one slot: every corner, and points about a metre apart along every stretch,
  // facing the middle of what the site allows.
  std::vector<std::vector<double>> anchors(const std::vector<CandidateSpace>& set) const;

  void seed_from_fewer(const TopPoints& fewer, int k, TopPoints& top);

  // Combinations of anchors seed the search: they include the layouts an installer would try
  // first (corner pairs facing the diagonals). All k-subsets when they are few, else a
  // deterministic sample.
  void seed_combinations(int k, int mains, TopPoints& top);

  const FloorPlan& plan_;
  std::vector<CandidateSpace> spaces_;
  std::vector<CandidateSpace> mains_spaces_;
  RoomEvaluator& evaluator_;
  const PlannerOptions& options_;
  std::size_t room_;
  std::size_t per_beacon_;
};

// What the installer is given: millimetres and tenths of a degree. The rounded beacon is kept
// only if it still passes every placement rule.
coverage::Beacon rounded(const FloorPlan& plan, coverage::Beacon b);

// The share of a room's navigable cells that are localizable, on a grid filled for the room.
double localizable_share(const coverage::RoomCells& rc);

// Whether NLopt knows an algorithm by this name (as nlopt::algorithm_from_string reads it).
bool known_algorithm(const std::string& name);

}  // namespace sappo::planner::detail
