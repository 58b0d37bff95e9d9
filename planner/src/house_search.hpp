// The house planner's discrete search over a candidate pool (internal header).
//
// Cover (plan --house): the fewest beacons that bring every room with a goal to its need.
// A greedy pick (the candidate adding most localizable cells where rooms still fall short,
// a small credit for floor first heard guiding it towards pairs) fills the house; a prune
// removes every beacon the others make redundant (battery ones first, then the least useful);
// then destroy-and-repair rounds take a few beacons out around a room, fill and prune again,
// and keep the result when it has no more beacons (more mains, then a larger share, at equal
// counts). Greedy set cover over discrete wall poses is within O(ln m) of the optimum
// (SIGSPATIAL 2019); the rounds recover much of what greedy leaves.
//
// Budget (plan --budget N): at most N beacons maximising the localizable area; the same greedy
// on the area itself, then the same rounds with the count held at N.
#pragma once

#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "house_state.hpp"

namespace sappo::planner::detail {

struct SearchSettings {
  bool budget_mode = false;
  int budget = 0;        // budget mode: at most this many beacons
  int max_per_room = 8;  // beacons mounted on one room's walls
  double min_separation_m = 0.25;
  double guide = 0.1;  // credit for a cell first heard, in cells
  int threads = 1;
};

// The rank of a plan (SPEC §18): fewer beacons, then more mains ones, then a larger share;
// in budget mode the share alone (within the budget).
struct Rank {
  std::uint64_t deficit = 0;  // counted cells still missing from the rooms' needs
  std::size_t beacons = 0;
  int mains = 0;
  double m2 = 0.0;
};

class HouseSearch {
 public:
  HouseSearch(HouseState& state, SearchSettings settings);

  // Greedy additions until every room is satisfied (cover) or the budget is spent; false when
  // rooms still fall short and no candidate helps them any more.
  // `tabu`: candidates not to pick (a round's removed beacons, so that it tries others).
  bool fill(const std::vector<std::uint32_t>* tabu = nullptr);
  // Removes redundant beacons (cover mode) among those touching the rooms flagged (all: null).
  void prune(const std::vector<std::uint8_t>* rooms = nullptr);
  // Destroy-and-repair rounds, deterministic for the generator's seed.
  void improve(int rounds, std::mt19937_64& rng);
  // Battery beacons traded one for one against mains candidates that keep every room satisfied.
  void prefer_mains();

  // After the pool grew (the refinement's new poses): their gains are computed when next asked.
  void adopt_new_candidates();
  // After the rooms' needs changed (HouseState::set_need): every gain and cost is redone.
  void needs_changed();
  void add(std::uint32_t candidate);
  void remove(std::uint32_t candidate);

  Rank rank() const;
  bool better(const Rank& a, const Rank& b) const;
  // The largest localizable area seen with n beacons chosen, and that set (search grid).
  const std::vector<double>& best_m2_by_count() const { return best_m2_; }
  const std::vector<std::uint32_t>& best_set(std::size_t n) const { return best_sets_[n]; }
  // The same, or nothing when no set of n beacons was seen.
  std::vector<std::uint32_t> best_set_or_none(std::size_t n) const {
    return n < best_sets_.size() ? best_sets_[n] : std::vector<std::uint32_t>{};
  }

 private:
  double score(std::uint32_t candidate, const std::vector<RoomDelta>& delta) const;
  std::vector<std::uint32_t> options() const;  // the candidates a fill may pick from
  bool eligible(std::uint32_t candidate) const;
  void refresh(std::vector<std::uint32_t>& stale);  // recomputes their gains, clears the list
  void touch(std::uint32_t candidate);              // marks the gains its rooms feed stale
  void observe();

  HouseState& state_;
  SearchSettings settings_;
  std::vector<double> gain_;
  std::vector<std::uint8_t> stale_;  // gain_ to be recomputed before it is read
  std::vector<double> loss_;         // a chosen beacon's removal cost in m² (-inf: a room needs it)
  std::vector<std::uint8_t> loss_stale_;
  std::vector<double> best_m2_;
  std::vector<std::vector<std::uint32_t>> best_sets_;
};

// Runs f(i) for i in [0, n) on up to `threads` threads; results must go to slots of their own.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& f);

}  // namespace sappo::planner::detail
