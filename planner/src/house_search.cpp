#include "house_search.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <tuple>
#include <mutex>
#include <optional>
#include <thread>

namespace sappo::planner::detail {
namespace {

constexpr double kNone = -std::numeric_limits<double>::infinity();
// Greedy picks that only widen the floor heard once (no cell localizable yet) before the
// search gives a room up: two are enough to make a pair.
constexpr int kGuideOnlyPicks = 2;
// A destroy-and-repair round takes out 1 to this many beacons round a room (measured on the
// example house over five seeds: 3 gives 19.4 beacons on average, 5 gives 19.8).
constexpr std::size_t kMostOut = 3;
// What a localizable cell beyond a room's need is worth to the cover search, in cells.
constexpr double kBeyond = 1e-3;

}  // namespace

void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& f) {
  const std::size_t workers = std::min<std::size_t>(static_cast<std::size_t>(std::max(1, threads)), n);
  if (workers <= 1) {
    for (std::size_t i = 0; i < n; ++i) f(i);
    return;
  }
  std::exception_ptr failure;
  std::mutex failure_mutex;
  std::vector<std::thread> pool;
  for (std::size_t w = 0; w < workers; ++w) {
    pool.emplace_back([&, w] {
      try {
        for (std::size_t i = w; i < n; i += workers) f(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    });
  }
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

HouseSearch::HouseSearch(HouseState& state, SearchSettings settings)
    : state_(state),
      settings_(settings),
      gain_(state.pool().size(), kNone),
      stale_(state.pool().size(), 1),
      loss_(state.pool().size(), kNone),
      loss_stale_(state.pool().size(), 1) {}

Rank HouseSearch::rank() const {
  Rank r;
  r.beacons = state_.chosen().size();
  r.mains = state_.mains();
  r.m2 = state_.localizable_m2();
  for (std::size_t room = 0; room < state_.room_count(); ++room) r.deficit += state_.deficit(room);
  return r;
}

bool HouseSearch::better(const Rank& a, const Rank& b) const {
  if (settings_.budget_mode) return a.m2 > b.m2 + 1e-9;
  if (a.deficit != b.deficit) return a.deficit < b.deficit;
  if (a.beacons != b.beacons) return a.beacons < b.beacons;
  if (a.mains != b.mains) return a.mains > b.mains;
  return a.m2 > b.m2 + 1e-9;
}

double HouseSearch::score(std::uint32_t, const std::vector<RoomDelta>& delta) const {
  double s = 0.0;
  for (const RoomDelta& d : delta) {
    const RoomGoal& goal = state_.goal(d.room);
    if (settings_.budget_mode) {
      s += goal.weight_m2 * (d.localizable + settings_.guide * d.first_heard);
    } else {
      // Up to the room's deficit, then a little for the share beyond it (ties between beacons
      // that both complete a room go to the one that localizes more).
      const std::uint32_t useful = std::min(d.localizable, state_.deficit(d.room));
      s += useful + settings_.guide * d.first_heard + kBeyond * (d.localizable - useful);
    }
  }
  return s;
}

bool HouseSearch::eligible(std::uint32_t candidate) const {
  if (state_.has(candidate)) return false;
  const PoolBeacon& c = state_.pool()[candidate];
  if (state_.mounted_in(c.room) >= settings_.max_per_room) return false;
  for (const std::uint32_t other : state_.mounted(c.room)) {
    if (geometry::distance(state_.pool()[other].beacon.position(), c.beacon.position()) < settings_.min_separation_m) {
      return false;
    }
  }
  return true;
}

void HouseSearch::refresh(std::vector<std::uint32_t>& stale) {
  parallel_for(stale.size(), settings_.threads, [&](std::size_t i) {
    const std::uint32_t c = stale[i];
    gain_[c] = state_.has(c) ? kNone : score(c, state_.gain(c, !settings_.budget_mode));
  });
  for (const std::uint32_t c : stale) stale_[c] = 0;
  stale.clear();
}

void HouseSearch::touch(std::uint32_t candidate) {
  for (const std::uint32_t room : state_.pool()[candidate].rooms) {
    for (const std::uint32_t c : state_.pool().touching(room)) stale_[c] = loss_stale_[c] = 1;
  }
  stale_[candidate] = loss_stale_[candidate] = 1;
}

void HouseSearch::adopt_new_candidates() {
  for (auto c = static_cast<std::uint32_t>(gain_.size()); c < state_.pool().size(); ++c) {
    gain_.push_back(kNone);
    stale_.push_back(1);
    loss_.push_back(kNone);
    loss_stale_.push_back(1);
  }
}

void HouseSearch::needs_changed() {
  std::fill(stale_.begin(), stale_.end(), 1);
  std::fill(loss_stale_.begin(), loss_stale_.end(), 1);
}

void HouseSearch::observe() {
  const std::size_t n = state_.chosen().size();
  if (best_m2_.size() <= n) {
    best_m2_.resize(n + 1, -1.0);
    best_sets_.resize(n + 1);
  }
  const double m2 = state_.localizable_m2();
  if (m2 > best_m2_[n]) {
    best_m2_[n] = m2;
    best_sets_[n] = state_.chosen();
    std::sort(best_sets_[n].begin(), best_sets_[n].end());
  }
}

void HouseSearch::add(std::uint32_t candidate) {
  state_.add(candidate);
  touch(candidate);
  observe();
}

void HouseSearch::remove(std::uint32_t candidate) {
  state_.remove(candidate);
  touch(candidate);
  observe();
}

std::vector<std::uint32_t> HouseSearch::options() const {
  std::vector<std::uint32_t> out;
  if (settings_.budget_mode) {
    out.resize(gain_.size());
    for (std::uint32_t c = 0; c < gain_.size(); ++c) out[c] = c;
    return out;
  }
  for (std::size_t r = 0; r < state_.room_count(); ++r) {
    if (state_.satisfied(r)) continue;
    const auto& touching = state_.pool().touching(r);
    out.insert(out.end(), touching.begin(), touching.end());
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

bool HouseSearch::fill(const std::vector<std::uint32_t>* tabu) {
  int guide_only = 0;
  bool first = true;
  // Which of two candidates goes first: the larger gain, then mains, then the lower index.
  auto ahead = [&](std::uint32_t a, std::uint32_t b) {
    if (gain_[a] != gain_[b]) return gain_[a] > gain_[b];
    const bool ma = state_.pool()[a].mains, mb = state_.pool()[b].mains;
    if (ma != mb) return ma;
    return a < b;
  };
  while (true) {
    if (settings_.budget_mode) {
      if (state_.chosen().size() >= static_cast<std::size_t>(settings_.budget)) return true;
    } else if (state_.all_satisfied()) {
      return true;
    }
    // The candidates that can gain (in cover mode only those reaching a room still short). The
    // first pick brings every stale gain up to date (beacons taken out raise gains); after it,
    // the pick is lazy: a gain only falls as beacons are added, but for the rare pair that
    // completes a fix, so a stale gain bounds the fresh one, and only the leaders are redone.
    std::vector<std::uint32_t> candidates = options();
    if (first) {
      std::vector<std::uint32_t> stale;
      for (const std::uint32_t c : candidates) {
        if (stale_[c]) stale.push_back(c);
      }
      refresh(stale);
      first = false;
    }
    candidates.erase(
        std::remove_if(candidates.begin(), candidates.end(), [&](std::uint32_t c) { return !(gain_[c] > 0.0); }),
        candidates.end());
    auto later = [&](std::uint32_t a, std::uint32_t b) { return ahead(b, a); };
    std::make_heap(candidates.begin(), candidates.end(), later);
    std::optional<std::uint32_t> best;
    while (!candidates.empty()) {
      std::pop_heap(candidates.begin(), candidates.end(), later);
      const std::uint32_t c = candidates.back();
      candidates.pop_back();
      if (stale_[c]) {
        std::vector<std::uint32_t> one{c};
        refresh(one);
        if (gain_[c] > 0.0) {
          candidates.push_back(c);
          std::push_heap(candidates.begin(), candidates.end(), later);
        }
        continue;
      }
      if (!eligible(c)) continue;
      if (tabu && std::find(tabu->begin(), tabu->end(), c) != tabu->end()) continue;
      best = c;
      break;
    }
    if (!best) return false;
    // Whether it makes any cell localizable, or only widens the floor heard once.
    bool localizes = false;
    for (const RoomDelta& d : state_.gain(*best, !settings_.budget_mode)) {
      localizes = localizes ||
                  (settings_.budget_mode ? d.localizable > 0 : std::min(d.localizable, state_.deficit(d.room)) > 0);
    }
    guide_only = localizes ? 0 : guide_only + 1;
    if (guide_only > kGuideOnlyPicks) return false;
    add(*best);
  }
}

void HouseSearch::prune(const std::vector<std::uint8_t>* rooms) {
  if (settings_.budget_mode) return;
  while (true) {
    std::vector<std::uint32_t> options;
    for (const std::uint32_t c : state_.chosen()) {
      const PoolBeacon& p = state_.pool()[c];
      if (p.kept) continue;
      if (rooms && std::none_of(p.rooms.begin(), p.rooms.end(), [&](std::uint32_t r) { return (*rooms)[r] != 0; }) &&
          !p.rooms.empty()) {
        continue;
      }
      options.push_back(c);
    }
    // What each would cost to remove (kNone: a room needs it), redone only where the last
    // removal changed a room it reaches.
    std::vector<std::uint32_t> stale;
    for (const std::uint32_t c : options) {
      if (loss_stale_[c]) stale.push_back(c);
    }
    parallel_for(stale.size(), settings_.threads, [&](std::size_t i) {
      const std::uint32_t c = stale[i];
      loss_[c] = 0.0;
      for (const RoomDelta& d : state_.loss(c)) {
        if (state_.localizable(d.room) - d.localizable < state_.goal(d.room).need) {
          loss_[c] = kNone;  // needed
          return;
        }
        loss_[c] += d.localizable * state_.goal(d.room).weight_m2;
      }
    });
    for (const std::uint32_t c : stale) loss_stale_[c] = 0;
    std::vector<double> cost(options.size());
    for (std::size_t i = 0; i < options.size(); ++i) cost[i] = loss_[options[i]];
    // Battery beacons go first, then the one whose loss costs least.
    std::size_t pick = options.size();
    for (std::size_t i = 0; i < options.size(); ++i) {
      if (cost[i] == kNone) continue;
      if (pick == options.size()) {
        pick = i;
        continue;
      }
      const bool mi = state_.pool()[options[i]].mains, mp = state_.pool()[options[pick]].mains;
      if (mi != mp ? !mi : cost[i] < cost[pick]) pick = i;
    }
    if (pick == options.size()) return;
    remove(options[pick]);
  }
}

void HouseSearch::improve(int rounds, std::mt19937_64& rng) {
  std::vector<std::size_t> rooms;
  for (std::size_t r = 0; r < state_.room_count(); ++r) {
    if (state_.goal(r).cells > 0) rooms.push_back(r);
  }
  if (rooms.empty()) return;
  for (int round = 0; round < rounds; ++round) {
    const std::size_t room = rooms[std::uniform_int_distribution<std::size_t>(0, rooms.size() - 1)(rng)];
    std::vector<std::uint32_t> around;
    for (const std::uint32_t c : state_.chosen()) {
      const PoolBeacon& p = state_.pool()[c];
      if (!p.kept && std::binary_search(p.rooms.begin(), p.rooms.end(), static_cast<std::uint32_t>(room)))
        around.push_back(c);
    }
    if (around.empty()) continue;
    const std::size_t out =
        std::uniform_int_distribution<std::size_t>(1, std::min<std::size_t>(kMostOut, around.size()))(rng);
    std::shuffle(around.begin(), around.end(), rng);
    around.resize(out);
    const Rank before = rank();
    std::vector<std::uint32_t> old = state_.chosen();
    std::sort(old.begin(), old.end());
    auto was = [&](std::uint32_t c) { return std::binary_search(old.begin(), old.end(), c); };
    std::vector<std::uint8_t> scope(state_.room_count(), 0);
    for (const std::uint32_t c : around) {
      for (const std::uint32_t r : state_.pool()[c].rooms) scope[r] = 1;
      remove(c);
    }
    fill(&around);
    for (const std::uint32_t c : state_.chosen()) {
      if (was(c)) continue;
      for (const std::uint32_t r : state_.pool()[c].rooms) scope[r] = 1;
    }
    prune(&scope);
    // Kept unless it needs more beacons (or leaves a room short): equal counts move the search
    // along the plateau, whatever their share, which the refinement raises afterwards.
    const Rank after = rank();
    const bool keep = settings_.budget_mode
                          ? !better(before, after)
                          : std::tie(after.deficit, after.beacons) <= std::tie(before.deficit, before.beacons);
    if (keep) continue;
    // Worse: back to the set before the round.
    const std::vector<std::uint32_t> now = state_.chosen();
    for (const std::uint32_t c : now) {
      if (!was(c)) remove(c);
    }
    for (const std::uint32_t c : old) {
      if (!state_.has(c)) add(c);
    }
  }
}

void HouseSearch::prefer_mains() {
  if (settings_.budget_mode) return;
  const std::vector<std::uint32_t> start = state_.chosen();
  for (const std::uint32_t c : start) {
    const PoolBeacon& battery = state_.pool()[c];
    if (battery.kept || battery.mains || !state_.has(c)) continue;
    remove(c);
    std::vector<std::uint32_t> options;
    for (const std::uint32_t r : battery.rooms) {
      for (const std::uint32_t m : state_.pool().touching(r)) {
        if (m != c && state_.pool()[m].mains && eligible(m)) options.push_back(m);
      }
    }
    std::sort(options.begin(), options.end());
    options.erase(std::unique(options.begin(), options.end()), options.end());
    std::uint32_t deficit = 0;
    for (std::size_t r = 0; r < state_.room_count(); ++r) deficit += state_.deficit(r);
    std::vector<double> value(options.size(), kNone);
    parallel_for(options.size(), settings_.threads, [&](std::size_t i) {
      std::uint32_t restored = 0;
      double m2 = 0.0;
      for (const RoomDelta& d : state_.gain(options[i], false)) {
        restored += std::min(d.localizable, state_.deficit(d.room));
        m2 += d.localizable * state_.goal(d.room).weight_m2;
      }
      if (restored == deficit) value[i] = m2;
    });
    std::size_t pick = options.size();
    for (std::size_t i = 0; i < options.size(); ++i) {
      if (value[i] != kNone && (pick == options.size() || value[i] > value[pick])) pick = i;
    }
    add(pick == options.size() ? c : options[pick]);
  }
}

}  // namespace sappo::planner::detail
