// The house planner's working state (internal header): a pool of candidate beacons with the
// cells each hears, the beacons chosen, and per cell who hears it and whether it is
// localizable. Adding or removing a beacon touches only the cells it hears, and localizable is
// monotone in the set (a beacon more never loses a cell: HDOP only falls, and three beacons
// off one line leave no mirror), so the gain of a candidate is counted on its own cells.
#pragma once

#include <atomic>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "house_cells.hpp"
#include "sappo/coverage/scene.hpp"

namespace sappo::planner::detail {

using coverage::Beacon;

// A pose a beacon may take and what it hears there.
struct PoolBeacon {
  Beacon beacon;
  std::vector<std::uint32_t> cells;  // navigable cells it hears, ascending
  std::vector<std::uint32_t> rooms;  // rooms with a counted cell among them, ascending
  std::size_t room = 0;              // the room whose wall it hangs on
  bool kept = false;                 // on the wall already: never moved or removed
  bool mains = false;
  // Where it sits in its room's candidate space (for the optimiser's refinement).
  std::size_t space = 0;  // index into the room's spaces (one per arc)
  double u = 0.0, v = 0.0;
};

// The candidates, and one scratch entry after them (index size()) that the refinement fills
// with each pose it tries, so that a pose is scored by the same code as every candidate.
class CandidatePool {
 public:
  CandidatePool() : pool_(1), beacons_(1) {}
  std::size_t size() const { return pool_.size() - 1; }
  const PoolBeacon& operator[](std::size_t i) const { return pool_[i]; }
  std::span<const Beacon> beacons() const { return beacons_; }
  // The candidates with a counted cell in room r.
  const std::vector<std::uint32_t>& touching(std::size_t r) const { return touching_[r]; }
  void set_rooms(std::size_t rooms) { touching_.resize(rooms); }
  std::uint32_t add(PoolBeacon b);
  std::uint32_t scratch() const { return static_cast<std::uint32_t>(size()); }
  void set_scratch(PoolBeacon b);

 private:
  std::vector<PoolBeacon> pool_;
  std::vector<Beacon> beacons_;  // pool_[i].beacon, contiguous for the localizable rule
  std::vector<std::vector<std::uint32_t>> touching_;
};

// What a room asks of the plan: its counted cells (all its navigable cells, or its corridor's
// with --cover routes) and how many of them must be localizable.
struct RoomGoal {
  std::uint32_t cells = 0;  // counted cells
  std::uint32_t need = 0;   // counted cells that must be localizable (0: no target)
  double weight_m2 = 0.0;   // area one counted cell stands for
};

// Per room, cells that change from not localizable to localizable (gain) or back (loss), and
// cells no chosen beacon hears yet that the candidate would (the search's guide towards pairs).
struct RoomDelta {
  std::uint32_t room = 0;
  std::uint32_t localizable = 0;
  std::uint32_t first_heard = 0;
};

class HouseState {
 public:
  HouseState(const coverage::Scene& scene, const HouseCells& cells, const CandidatePool& pool,
             std::vector<std::uint8_t> counted, std::vector<RoomGoal> goals);

  const HouseCells& cells() const { return cells_; }
  const CandidatePool& pool() const { return pool_; }
  const std::vector<std::uint32_t>& chosen() const { return chosen_; }  // in the order added
  bool has(std::uint32_t candidate) const { return slot_of_.count(candidate) > 0; }
  std::size_t room_count() const { return goals_.size(); }
  const RoomGoal& goal(std::size_t r) const { return goals_[r]; }
  void set_need(std::size_t r, std::uint32_t need) { goals_[r].need = need; }
  std::uint32_t localizable(std::size_t r) const { return localizable_[r]; }
  bool satisfied(std::size_t r) const { return localizable_[r] >= goals_[r].need; }
  bool all_satisfied() const;
  std::uint32_t deficit(std::size_t r) const { return satisfied(r) ? 0 : goals_[r].need - localizable_[r]; }
  // Localizable area over every room with a goal's cells, m² (the search grid's estimate).
  double localizable_m2() const;
  int mains() const;
  // Chosen beacons mounted in room r.
  int mounted_in(std::size_t r) const { return static_cast<int>(mounted_[r].size()); }
  const std::vector<std::uint32_t>& mounted(std::size_t r) const { return mounted_[r]; }

  void add(std::uint32_t candidate);
  void remove(std::uint32_t candidate);

  // What adding a candidate (not chosen) would change, per room it touches; thread-safe.
  // `skip_satisfied`: rooms already at their need count nothing (the cover search's view).
  std::vector<RoomDelta> gain(std::uint32_t candidate, bool skip_satisfied) const;
  // What removing a chosen one would lose (first_heard counts cells left unheard).
  std::vector<RoomDelta> loss(std::uint32_t candidate) const;
  // Gains and losses counted so far: the search's objective evaluations.
  std::size_t evaluations() const { return evaluations_.load(); }

 private:
  static constexpr int kInline = 8;
  int heard_by(std::uint32_t cell, int* candidates, int capacity) const;
  bool judge(std::uint32_t cell, const int* candidates, int n) const;
  void relist(std::uint32_t cell, std::uint16_t slot, bool insert);

  const coverage::Scene& scene_;
  const HouseCells& cells_;
  const CandidatePool& pool_;
  std::vector<std::uint8_t> counted_;
  std::vector<RoomGoal> goals_;
  std::vector<std::uint32_t> localizable_;
  std::vector<std::vector<std::uint32_t>> mounted_;
  std::vector<std::uint32_t> chosen_;
  std::unordered_map<std::uint32_t, std::uint16_t> slot_of_;
  std::vector<std::uint32_t> candidate_of_slot_;
  std::vector<std::uint16_t> free_slots_;
  // Per cell: how many chosen beacons hear it, their slots (the first kInline inline, the rest
  // in overflow_), and whether it is localizable.
  std::vector<std::uint16_t> count_;
  std::vector<std::uint16_t> slots_;
  std::unordered_map<std::uint32_t, std::vector<std::uint16_t>> overflow_;
  std::vector<std::uint8_t> localizable_cell_;
  mutable std::atomic<std::size_t> evaluations_{0};
};

}  // namespace sappo::planner::detail
