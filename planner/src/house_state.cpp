#include "house_state.hpp"

#include <algorithm>
#include <stdexcept>

#include "sappo/coverage/localizable.hpp"

namespace sappo::planner::detail {

std::uint32_t CandidatePool::add(PoolBeacon b) {
  const auto id = static_cast<std::uint32_t>(size());
  for (const std::uint32_t r : b.rooms) touching_[r].push_back(id);
  beacons_.insert(beacons_.end() - 1, b.beacon);
  pool_.insert(pool_.end() - 1, std::move(b));
  return id;
}

void CandidatePool::set_scratch(PoolBeacon b) {
  beacons_.back() = b.beacon;
  pool_.back() = std::move(b);
}

HouseState::HouseState(const coverage::Scene& scene, const HouseCells& cells, const CandidatePool& pool,
                       std::vector<std::uint8_t> counted, std::vector<RoomGoal> goals)
    : scene_(scene),
      cells_(cells),
      pool_(pool),
      counted_(std::move(counted)),
      goals_(std::move(goals)),
      localizable_(goals_.size(), 0),
      mounted_(goals_.size()),
      count_(cells.size(), 0),
      slots_(cells.size() * kInline, 0),
      localizable_cell_(cells.size(), 0) {}

bool HouseState::all_satisfied() const {
  for (std::size_t r = 0; r < goals_.size(); ++r) {
    if (!satisfied(r)) return false;
  }
  return true;
}

double HouseState::localizable_m2() const {
  double m2 = 0.0;
  for (std::size_t r = 0; r < goals_.size(); ++r) m2 += localizable_[r] * goals_[r].weight_m2;
  return m2;
}

int HouseState::mains() const {
  int n = 0;
  for (const std::uint32_t c : chosen_) n += pool_[c].mains;
  return n;
}

// The candidates hearing a cell, ascending (the order coverage_grid takes a plan's beacons in,
// when the pool holds them in the plan's order).
int HouseState::heard_by(std::uint32_t cell, int* candidates, int capacity) const {
  const int n = count_[cell];
  if (n > capacity) throw std::length_error("house planner: more beacons hear a cell than it holds");
  const std::uint16_t* inline_slots = &slots_[static_cast<std::size_t>(cell) * kInline];
  for (int k = 0; k < std::min(n, kInline); ++k) candidates[k] = static_cast<int>(candidate_of_slot_[inline_slots[k]]);
  if (n > kInline) {
    const auto& more = overflow_.at(cell);
    for (int k = kInline; k < n; ++k)
      candidates[k] = static_cast<int>(candidate_of_slot_[more[static_cast<std::size_t>(k - kInline)]]);
  }
  std::sort(candidates, candidates + n);
  return n;
}

bool HouseState::judge(std::uint32_t cell, const int* candidates, int n) const {
  if (n < 2) return false;
  const auto& sys = scene_.system();
  const auto verdict = coverage::judge_point(
      cells_.centre(cell), true, pool_.beacons(), candidates, n, sys.emitter_height_m, sys.hdop_max, [&](Vec2 mirror) {
        const std::uint32_t m = cells_.lookup(mirror);
        if (m == kNoCell) return false;
        for (int k = 0; k < n; ++k) {
          const auto& heard = pool_[static_cast<std::size_t>(candidates[k])].cells;
          if (!std::binary_search(heard.begin(), heard.end(), m)) return false;
        }
        return true;
      });
  return verdict.localizable;
}

void HouseState::relist(std::uint32_t cell, std::uint16_t slot, bool insert) {
  std::uint16_t* inline_slots = &slots_[static_cast<std::size_t>(cell) * kInline];
  const int n = count_[cell];
  if (insert) {
    if (n == 0xFFFF) throw std::length_error("house planner: more than 65535 beacons hear a cell");
    if (n < kInline) {
      inline_slots[n] = slot;
    } else {
      overflow_[cell].push_back(slot);
    }
    ++count_[cell];
    return;
  }
  // Removal: the last slot takes the place of the one removed.
  auto last = [&]() -> std::uint16_t {
    if (n > kInline) {
      auto& more = overflow_[cell];
      const std::uint16_t s = more.back();
      more.pop_back();
      if (more.empty()) overflow_.erase(cell);
      return s;
    }
    return inline_slots[n - 1];
  };
  for (int k = 0; k < std::min(n, kInline); ++k) {
    if (inline_slots[k] != slot) continue;
    inline_slots[k] = last();
    --count_[cell];
    return;
  }
  auto& more = overflow_[cell];
  const auto it = std::find(more.begin(), more.end(), slot);
  *it = more.back();
  more.pop_back();
  if (more.empty()) overflow_.erase(cell);
  --count_[cell];
}

void HouseState::add(std::uint32_t candidate) {
  std::uint16_t slot = 0;
  if (!free_slots_.empty()) {
    slot = free_slots_.back();
    free_slots_.pop_back();
    candidate_of_slot_[slot] = candidate;
  } else {
    if (candidate_of_slot_.size() >= 0xFFFF) throw std::length_error("house planner: more than 65535 beacons");
    slot = static_cast<std::uint16_t>(candidate_of_slot_.size());
    candidate_of_slot_.push_back(candidate);
  }
  slot_of_[candidate] = slot;
  chosen_.push_back(candidate);
  mounted_[pool_[candidate].room].push_back(candidate);
  std::vector<int> heard(64);
  for (const std::uint32_t cell : pool_[candidate].cells) {
    relist(cell, slot, true);
    if (!counted_[cell] || localizable_cell_[cell]) continue;
    if (heard.size() < count_[cell]) heard.resize(count_[cell]);
    const int n = heard_by(cell, heard.data(), static_cast<int>(heard.size()));
    if (judge(cell, heard.data(), n)) {
      localizable_cell_[cell] = 1;
      ++localizable_[static_cast<std::size_t>(cells_.room(cell))];
    }
  }
}

void HouseState::remove(std::uint32_t candidate) {
  const auto it = slot_of_.find(candidate);
  if (it == slot_of_.end()) return;
  const std::uint16_t slot = it->second;
  slot_of_.erase(it);
  free_slots_.push_back(slot);
  chosen_.erase(std::find(chosen_.begin(), chosen_.end(), candidate));
  auto& here = mounted_[pool_[candidate].room];
  here.erase(std::find(here.begin(), here.end(), candidate));
  std::vector<int> heard(64);
  for (const std::uint32_t cell : pool_[candidate].cells) {
    relist(cell, slot, false);
    if (!counted_[cell] || !localizable_cell_[cell]) continue;
    if (heard.size() < count_[cell]) heard.resize(count_[cell]);
    const int n = heard_by(cell, heard.data(), static_cast<int>(heard.size()));
    if (!judge(cell, heard.data(), n)) {
      localizable_cell_[cell] = 0;
      --localizable_[static_cast<std::size_t>(cells_.room(cell))];
    }
  }
}

namespace {

// Per-room tallies over a candidate's cells, which come room by room (ids are contiguous).
struct Tally {
  std::vector<RoomDelta> rooms;
  RoomDelta& at(std::uint32_t room) {
    if (rooms.empty() || rooms.back().room != room) rooms.push_back({room, 0, 0});
    return rooms.back();
  }
};

}  // namespace

std::vector<RoomDelta> HouseState::gain(std::uint32_t candidate, bool skip_satisfied) const {
  ++evaluations_;
  Tally tally;
  std::vector<int> heard(64);
  const auto& cells = pool_[candidate].cells;
  for (auto it = cells.begin(); it != cells.end(); ++it) {
    const std::uint32_t cell = *it;
    if (!counted_[cell] || localizable_cell_[cell]) continue;
    const auto room = static_cast<std::uint32_t>(cells_.room(cell));
    if (skip_satisfied && satisfied(room)) {
      // The rest of this room's cells count no more: on to the next room's.
      it = std::lower_bound(it, cells.end(), cells_.room_end(room)) - 1;
      continue;
    }
    const int n = count_[cell];
    if (n == 0) {
      ++tally.at(room).first_heard;
      continue;
    }
    if (heard.size() < static_cast<std::size_t>(n) + 1) heard.resize(static_cast<std::size_t>(n) + 1);
    heard_by(cell, heard.data(), n);
    heard[static_cast<std::size_t>(n)] = static_cast<int>(candidate);
    std::sort(heard.begin(), heard.begin() + n + 1);
    if (judge(cell, heard.data(), n + 1)) ++tally.at(room).localizable;
  }
  return tally.rooms;
}

std::vector<RoomDelta> HouseState::loss(std::uint32_t candidate) const {
  ++evaluations_;
  Tally tally;
  std::vector<int> heard(64);
  for (const std::uint32_t cell : pool_[candidate].cells) {
    if (!counted_[cell]) continue;
    const auto room = static_cast<std::uint32_t>(cells_.room(cell));
    const int n = count_[cell];
    if (n == 1) ++tally.at(room).first_heard;
    if (!localizable_cell_[cell]) continue;
    if (heard.size() < static_cast<std::size_t>(n)) heard.resize(static_cast<std::size_t>(n));
    heard_by(cell, heard.data(), n);
    const auto self = std::find(heard.begin(), heard.begin() + n, static_cast<int>(candidate));
    std::copy(self + 1, heard.begin() + n, self);
    if (!judge(cell, heard.data(), n - 1)) ++tally.at(room).localizable;
  }
  return tally.rooms;
}

}  // namespace sappo::planner::detail
