#include "sappo/planner/planner.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <optional>
#include <random>
#include <thread>

#include "sappo/geometry/io.hpp"
#include "sappo/geometry/walls.hpp"
#include "sappo/planner/candidates.hpp"

namespace sappo::planner {
namespace {

using Clock = std::chrono::steady_clock;

// Beacons of one room closer than this are treated as stacked and penalised.
constexpr double kMinSeparation_m = 0.25;
using geometry::Region;
using geometry::Vec2;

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
  RoomSearch(const FloorPlan& plan, std::vector<CandidateSpace> spaces,
             std::vector<CandidateSpace> mains_spaces, RoomEvaluator& evaluator,
             const PlannerOptions& options, std::size_t room)
      : plan_(plan), spaces_(std::move(spaces)), mains_spaces_(std::move(mains_spaces)),
        evaluator_(evaluator), options_(options), room_(room),
        per_beacon_(spaces_.size() > 1 ? 3 : 2) {}

  bool can_reach_mains() const {
    return std::any_of(mains_spaces_.begin(), mains_spaces_.end(), [](const auto& s) { return !s.empty(); });
  }

  // Beacons for the vector x: the first `mains` of them on the mains-reachable walls.
  std::vector<coverage::Beacon> decode(const double* x, int k, int mains) const {
    std::vector<coverage::Beacon> beacons;
    beacons.reserve(static_cast<std::size_t>(k));
    for (int i = 0; i < k; ++i) {
      const double* b = x + static_cast<std::size_t>(i) * per_beacon_;
      beacons.push_back(space_for(i, mains, per_beacon_ == 3 ? b[2] : 0.0).beacon_at(b[0], b[1], plan_));
    }
    return beacons;
  }

  double objective(const double* x, int k, int mains, TopPoints& top) {
    const auto beacons = decode(x, k, mains);
    double f = evaluator_.score(beacons).objective;
    // Two beacons in one spot are one beacon's worth of hardware wasted; keep them apart.
    for (std::size_t i = 0; i < beacons.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (geometry::distance(beacons[i].position(), beacons[j].position()) < kMinSeparation_m) f -= 1.0;
      }
    }
    top.offer(x, static_cast<std::size_t>(k) * per_beacon_, f);
    return f;
  }

  // `fewer`: what the search with one beacon fewer found, if it ran. Its best layouts, each
  // with one more beacon at every anchor, seed this search too: then k beacons never score
  // below the k − 1 found, however the room's walls happen to lie on the search grid.
  TopPoints run(int k, int mains = 0, const TopPoints* fewer = nullptr) {
    const std::size_t dims = static_cast<std::size_t>(k) * per_beacon_;
    TopPoints top(static_cast<std::size_t>(std::max(8, options_.final_checks)));
    seed_combinations(k, mains, top);
    if (fewer && mains == 0) seed_from_fewer(*fewer, k, top);
    struct Context {
      RoomSearch* search;
      int k;
      int mains;
      TopPoints* top;
    } ctx{this, k, mains, &top};
    auto f = [](unsigned, const double* x, double*, void* data) -> double {
      auto* c = static_cast<Context*>(data);
      return c->search->objective(x, c->k, c->mains, *c->top);
    };
    // Global stage over all k poses. NLopt may stop by throwing (e.g. roundoff_limited);
    // the best points are tracked in `top` either way.
    try {
      nlopt::opt global(options_.global_algorithm.c_str(), static_cast<unsigned>(dims));
      global.set_lower_bounds(std::vector<double>(dims, 0.0));
      global.set_upper_bounds(std::vector<double>(dims, 1.0));
      global.set_max_objective(f, &ctx);
      global.set_maxeval(options_.global_evals_per_dim * static_cast<int>(dims));
      std::vector<double> x(dims, 0.5);
      double fx = 0.0;
      global.optimize(x, fx);
    } catch (const std::exception&) {
    }
    // Local polish from the best few points found so far.
    const auto starts = top.points();
    for (std::size_t s = 0; s < std::min<std::size_t>(3, starts.size()); ++s) {
      try {
        nlopt::opt local(options_.local_algorithm.c_str(), static_cast<unsigned>(dims));
        local.set_lower_bounds(std::vector<double>(dims, 0.0));
        local.set_upper_bounds(std::vector<double>(dims, 1.0));
        local.set_max_objective(f, &ctx);
        local.set_maxeval(options_.local_evals_per_dim * static_cast<int>(dims));
        local.set_initial_step(std::vector<double>(dims, 0.05));
        local.set_xtol_abs(1e-4);
        std::vector<double> x = starts[s].first;
        double fx = 0.0;
        local.optimize(x, fx);
      } catch (const std::exception&) {
      }
    }
    return top;
  }

 private:
  const CandidateSpace& space_for(int slot, int mains, double arc_choice) const {
    const auto& set = slot < mains ? mains_spaces_ : spaces_;
    std::size_t s = std::min(set.size() - 1, static_cast<std::size_t>(arc_choice * static_cast<double>(set.size())));
    // An arc with no mains-reachable wall falls back to one that has.
    for (std::size_t t = 0; t < set.size() && set[s].empty(); ++t) s = (s + 1) % set.size();
    return set[s];
  }

  // Anchors of one slot: every corner, and points about a metre apart along every stretch,
  // facing the middle of what the site allows.
  std::vector<std::vector<double>> anchors(const std::vector<CandidateSpace>& set) const {
    std::vector<std::vector<double>> out;
    for (std::size_t s = 0; s < set.size(); ++s) {
      const auto& space = set[s];
      const double a = (static_cast<double>(s) + 0.5) / static_cast<double>(set.size());
      for (std::size_t i = 0; i < space.sites.size(); ++i) {
        const auto& site = space.sites[i];
        const int points = site.kind == MountSite::Kind::corner
                               ? 1
                               : std::max(1, static_cast<int>(std::round(site.param_length / 1.0)));
        for (int p = 0; p < points; ++p) {
          const double along = site.param_length * (p + 0.5) / points;
          std::vector<double> anchor{space.u_of(i, along), 0.5};
          if (per_beacon_ == 3) anchor.push_back(a);
          out.push_back(std::move(anchor));
        }
      }
    }
    return out;
  }

  void seed_from_fewer(const TopPoints& fewer, int k, TopPoints& top) {
    const auto extra = anchors(spaces_);
    const std::size_t head = static_cast<std::size_t>(k - 1) * per_beacon_;
    std::vector<double> x(static_cast<std::size_t>(k) * per_beacon_);
    for (std::size_t s = 0; s < std::min<std::size_t>(3, fewer.points().size()); ++s) {
      const auto& base = fewer.points()[s].first;
      if (base.size() != head) continue;
      std::copy(base.begin(), base.end(), x.begin());
      for (const auto& anchor : extra) {
        std::copy(anchor.begin(), anchor.end(), x.begin() + static_cast<std::ptrdiff_t>(head));
        objective(x.data(), k, 0, top);
      }
    }
  }

  // Combinations of anchors seed the search: they include the layouts an installer would try
  // first (corner pairs facing the diagonals). All k-subsets when they are few, else a
  // deterministic sample.
  void seed_combinations(int k, int mains, TopPoints& top) {
    const auto free_anchors = anchors(spaces_);
    const auto mains_anchors = mains > 0 ? anchors(mains_spaces_) : free_anchors;
    const std::size_t m = free_anchors.size();
    if (m == 0 || mains_anchors.empty()) return;
    const std::size_t kk = static_cast<std::size_t>(k);
    double combos = 1.0;
    for (std::size_t i = 0; i < kk; ++i) combos = combos * static_cast<double>(m - std::min(m, i)) / static_cast<double>(i + 1);
    std::vector<double> x(kk * per_beacon_);
    auto evaluate = [&](const std::vector<const std::vector<double>*>& pick) {
      for (std::size_t i = 0; i < kk; ++i) {
        std::copy(pick[i]->begin(), pick[i]->end(), x.begin() + static_cast<std::ptrdiff_t>(i * per_beacon_));
      }
      objective(x.data(), k, mains, top);
    };
    std::vector<const std::vector<double>*> pick(kk);
    if (mains == 0 && m >= kk && combos <= options_.seed_combinations) {
      std::vector<std::size_t> index(kk);
      for (std::size_t i = 0; i < kk; ++i) index[i] = i;
      while (true) {
        for (std::size_t i = 0; i < kk; ++i) pick[i] = &free_anchors[index[i]];
        evaluate(pick);
        std::size_t i = kk;
        while (i > 0 && index[i - 1] == m - kk + i - 1) --i;
        if (i == 0) break;
        ++index[i - 1];
        for (std::size_t j = i; j < kk; ++j) index[j] = index[j - 1] + 1;
      }
      return;
    }
    std::mt19937_64 rng(options_.seed * 0x9E3779B97F4A7C15ull + room_ * 1315423911ull +
                        static_cast<std::uint64_t>(k) * 97u + static_cast<std::uint64_t>(mains));
    for (int t = 0; t < options_.seed_combinations; ++t) {
      for (std::size_t i = 0; i < kk; ++i) {
        const auto& from = static_cast<int>(i) < mains ? mains_anchors : free_anchors;
        pick[i] = &from[std::uniform_int_distribution<std::size_t>(0, from.size() - 1)(rng)];
      }
      evaluate(pick);
    }
  }

  const FloorPlan& plan_;
  std::vector<CandidateSpace> spaces_;
  std::vector<CandidateSpace> mains_spaces_;
  RoomEvaluator& evaluator_;
  const PlannerOptions& options_;
  std::size_t room_;
  std::size_t per_beacon_;
};

// Dividing by a power of ten gives the double nearest the decimal (clean JSON numbers).
double round_to(double v, double step) {
  const double scale = std::round(1.0 / step);
  return std::round(v * scale) / scale;
}

// What the installer is given: millimetres and tenths of a degree. The rounded beacon is
// kept only if it still passes every placement rule.
coverage::Beacon rounded(const FloorPlan& plan, coverage::Beacon b) {
  coverage::Beacon r = b;
  r.x = round_to(b.x, 0.001);
  r.y = round_to(b.y, 0.001);
  r.yaw_deg = round_to(b.yaw_deg, 0.1);
  if (r.yaw_deg >= 360.0) r.yaw_deg -= 360.0;
  r.power = geometry::power_for(plan, r.position());
  return geometry::check_beacon_placement(plan, r) ? b : r;
}

int mains_count(const std::vector<coverage::Beacon>& beacons) {
  return static_cast<int>(std::count_if(beacons.begin(), beacons.end(),
                                        [](const auto& b) { return b.power == geometry::Power::mains; }));
}

struct Candidate {
  std::vector<coverage::Beacon> beacons;
  RoomCheck check;
};

// SPEC §8's order among layouts of one count: mains first, then share, then p95 HDOP.
bool better(const Candidate& a, const Candidate& b, double target) {
  const bool am = a.check.fraction >= target, bm = b.check.fraction >= target;
  if (am != bm) return am;
  if (am) {
    const int ma = mains_count(a.beacons), mb = mains_count(b.beacons);
    if (ma != mb) return ma > mb;
  }
  if (a.check.fraction != b.check.fraction) return a.check.fraction > b.check.fraction;
  return a.check.p95_hdop < b.check.p95_hdop;
}

}  // namespace

bool PlannerOptions::IsValid(geometry::FieldError* error) const {
  auto fail = [&](const std::string& field, const std::string& rule) {
    if (error) *error = {field, rule};
    return false;
  };
  if (!(target > 0.0 && target <= 1.0)) return fail("target", "must be in (0, 1]");
  if (max_per_room < 1 || max_per_room > 32) return fail("max_per_room", "must be in 1..32");
  if (threads < 1 || threads > 256) return fail("threads", "must be in 1..256");
  if (arcs.empty()) return fail("arcs", "at least one arc");
  for (double a : arcs) {
    if (!(a > 0.0 && a <= 180.0) || std::fmod(a, 22.5) != 0.0) {
      return fail("arcs", "a wall beacon's arc is a multiple of 22.5 up to 180, got " + std::to_string(a));
    }
  }
  if (!(search_cell_m >= 0.02 && search_cell_m <= 0.5)) return fail("search_cell_m", "must be in [0.02, 0.5]");
  if (!(final_cell_m >= 0.005 && final_cell_m <= 0.2)) return fail("final_cell_m", "must be in [0.005, 0.2]");
  if (nlopt_algorithm_from_string(global_algorithm.c_str()) < 0 ||
      nlopt_algorithm_from_string(local_algorithm.c_str()) < 0) {
    return fail("algorithms", "unknown NLopt algorithm name");
  }
  if (final_checks < 1) return fail("final_checks", "at least 1");
  if (global_evals_per_dim < 10 || local_evals_per_dim < 0 || seed_combinations < 0) {
    return fail("evaluation budgets", "global ≥ 10, local and seed ≥ 0");
  }
  return true;
}

FloorPlan planning_floorplan(const FloorPlan& plan, const PlannerOptions& options) {
  FloorPlan fp = plan;
  if (options.simplified) {
    fp.system.emitter_height_m = fp.system.beacon_height_m;
    fp.system.robot_radius_m = 0.0;
  }
  return fp;
}

RoomCheck check_room(const coverage::Scene& scene, std::size_t room,
                     std::span<const coverage::Beacon> beacons, const PlannerOptions& options) {
  RoomCheck out;
  if (beacons.size() < 2) return out;
  std::vector<Region> regions;
  regions.reserve(beacons.size());
  for (const auto& b : beacons) regions.push_back(scene.covered_region(b));
  if (options.simplified) {
    // The seed's criterion, exactly: two-beacon area over the navigable area.
    const Region& nav = scene.navigable(room);
    std::vector<Region> inside;
    for (const auto& r : regions) inside.push_back(intersection(r, nav));
    const double area = nav.area();
    out.fraction = area > 0 ? Region::at_least(inside, 2).area() / area : 0.0;
  }
  const auto grid = coverage::coverage_grid(scene, beacons, regions, options.final_cell_m, room);
  std::size_t cells = 0, good = 0;
  std::vector<double> hdops;
  for (std::size_t c = 0; c < grid.grid.size(); ++c) {
    if (grid.room[c] != static_cast<std::int16_t>(room) || !grid.navigable[c]) continue;
    ++cells;
    if (grid.localizable[c]) {
      ++good;
      hdops.push_back(static_cast<double>(grid.hdop[c]));
    }
  }
  if (!options.simplified) out.fraction = cells ? static_cast<double>(good) / static_cast<double>(cells) : 0.0;
  out.p95_hdop = hdops.empty() ? 0.0 : coverage::percentile(hdops, 95.0);
  return out;
}

RoomPlan plan_room(const coverage::Scene& scene, std::size_t room, const PlannerOptions& options,
                   const PlanProgress& progress) {
  const auto started = Clock::now();
  const FloorPlan& plan = scene.plan();
  RoomPlan rp;
  rp.room = room;
  rp.id = plan.rooms[room].id;
  auto finish = [&]() -> RoomPlan {
    rp.seconds = std::chrono::duration<double>(Clock::now() - started).count();
    return rp;
  };
  std::vector<CandidateSpace> spaces, mains_spaces;
  for (double arc : options.arcs) {
    auto space = candidate_space(plan, room, arc);
    if (space.empty()) continue;
    mains_spaces.push_back(within_cable_reach(space, plan));
    spaces.push_back(std::move(space));
  }
  const Criterion criterion = options.simplified ? Criterion::covered_two : Criterion::localizable;
  RoomEvaluator evaluator(scene, room, options.search_cell_m, criterion);
  if (evaluator.navigable_cells() == 0) {
    rp.target_met = true;
    rp.note = "no navigable area: nothing to localize";
    return finish();
  }
  if (spaces.empty()) {
    rp.note = "no mountable wall stretch or corner for the allowed arcs";
    return finish();
  }
  RoomSearch search(plan, std::move(spaces), std::move(mains_spaces), evaluator, options, room);
  // The final-grid check of the best few layouts a search found.
  auto best_of = [&](const TopPoints& top, int k, int mains, Candidate& best) {
    bool have = false;
    for (std::size_t i = 0; i < std::min<std::size_t>(static_cast<std::size_t>(options.final_checks), top.points().size()); ++i) {
      if (top.points()[i].second < -0.5) continue;  // a penalised (stacked) layout
      Candidate c;
      for (auto& b : search.decode(top.points()[i].first.data(), k, mains)) c.beacons.push_back(rounded(plan, b));
      c.check = check_room(scene, room, c.beacons, options);
      if (!have || better(c, best, options.target)) {
        best = std::move(c);
        have = true;
      }
    }
    return have;
  };
  rp.best_by_count.push_back(0.0);  // one beacon never localizes: k(p) ≥ 2 is required
  Candidate best_overall;
  bool have_best = false;
  std::optional<TopPoints> fewer;
  for (int k = 2; k <= options.max_per_room; ++k) {
    if (progress) progress(0, 0, rp.id, k);
    // The search grid ranks layouts; the final grid decides between the best few.
    Candidate best;
    TopPoints found = search.run(k, 0, fewer ? &*fewer : nullptr);
    const bool have = best_of(found, k, 0, best);
    fewer = std::move(found);
    rp.best_by_count.push_back(have ? best.check.fraction : 0.0);
    if (have && (!have_best || best.check.fraction > best_overall.check.fraction)) {
      best_overall = best;
      have_best = true;
    }
    if (have && best.check.fraction >= options.target) {
      best_overall = best;
      rp.target_met = true;
      // Among layouts of this count, mains power comes first (SPEC §8): try putting more of
      // them within reach of an outlet, most first, and keep the first that still reaches
      // the target.
      // Two tries bound the cost: all on mains, then one more than found so far.
      const int mains_now = mains_count(best.beacons);
      std::vector<int> tries;
      if (mains_now < k) tries.push_back(k);
      if (mains_now + 1 < k) tries.push_back(mains_now + 1);
      for (int m : tries) {
        if (!search.can_reach_mains()) break;
        if (progress) progress(0, 0, rp.id, k);
        Candidate powered;
        if (best_of(search.run(k, m), k, m, powered) && better(powered, best_overall, options.target)) {
          best_overall = std::move(powered);
          break;
        }
      }
      break;
    }
  }
  rp.evaluations = evaluator.evaluations();
  if (have_best) {
    rp.beacons = best_overall.beacons;
    rp.fraction = best_overall.check.fraction;
    rp.p95_hdop = best_overall.check.p95_hdop;
    const std::size_t n = rp.beacons.size();
    rp.best_with_one_fewer = n >= 2 ? rp.best_by_count[n - 2] : 0.0;
  }
  return finish();
}

PlanResult plan_house(const FloorPlan& input, const PlannerOptions& options,
                      const PlanProgress& progress) {
  PlanResult result;
  result.floorplan = planning_floorplan(input, options);
  result.options = options;
  const coverage::Scene scene(result.floorplan);
  const std::size_t rooms = scene.room_count();
  result.rooms.resize(rooms);

  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::mutex report_mutex;
  std::exception_ptr failure;
  auto worker = [&] {
    try {
      for (std::size_t r = next++; r < rooms; r = next++) {
        auto room_progress = [&](std::size_t, std::size_t, const std::string& room, int k) {
          std::lock_guard<std::mutex> lock(report_mutex);
          if (progress) progress(done.load(), rooms, room, k);
        };
        result.rooms[r] = plan_room(scene, r, options, room_progress);
        ++done;
        std::lock_guard<std::mutex> lock(report_mutex);
        if (progress) progress(done.load(), rooms, result.rooms[r].id, static_cast<int>(result.rooms[r].beacons.size()));
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(report_mutex);
      if (!failure) failure = std::current_exception();
      next = rooms;
    }
  };
  const int threads = std::max(1, std::min<int>(options.threads, static_cast<int>(rooms)));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);

  int next_id = 1;
  for (auto& rp : result.rooms) {
    for (auto& b : rp.beacons) {
      b.id = "B" + std::to_string(next_id++);
      result.beacons.push_back(b);
    }
  }
  // The whole house with every beacon: sound through open doors helps the neighbours.
  result.exact = coverage::exact_coverage(scene, result.beacons);
  result.grid = coverage::coverage_grid(scene, result.beacons, result.exact.beacon_regions,
                                        options.final_cell_m);
  result.house = coverage::summarize(scene, result.exact, result.grid, result.beacons.size());

  const auto& g = result.grid;
  for (const auto& o : result.floorplan.openings) {
    if (o.closed) continue;
    const auto& first = result.floorplan.rooms[static_cast<std::size_t>(result.floorplan.room_index(o.rooms[0]))];
    const geometry::Segment far = geometry::opening_far_side(o, first);
    const Vec2 mid = 0.5 * (o.segment.a + o.segment.b);
    const Vec2 far_mid = 0.5 * (far.a + far.b);
    const Vec2 d = o.segment.b - o.segment.a;
    Vec2 out = (1.0 / geometry::norm(d)) * Vec2{d.y, -d.x};
    if (geometry::point_in_ring(first.polygon, mid + 0.01 * out)) out = -1.0 * out;
    DoorwayCrossing dc;
    dc.id = o.id;
    dc.rooms = o.rooms;
    const Vec2 from = mid - 0.6 * out, to = far_mid + 0.6 * out;
    const double len = geometry::distance(from, to);
    const int steps = std::max(1, static_cast<int>(std::ceil(len / g.grid.cell)));
    std::size_t good = 0;
    dc.min_heard = 1 << 20;
    for (int s = 0; s <= steps; ++s) {
      const Vec2 p = from + (static_cast<double>(s) / steps) * (to - from);
      const auto cell = g.grid.cell_of(p);
      if (!cell || !g.navigable[*cell]) continue;
      ++dc.samples;
      dc.min_heard = std::min<int>(dc.min_heard, g.count[*cell]);
      dc.max_heard = std::max<int>(dc.max_heard, g.count[*cell]);
      if (g.localizable[*cell]) {
        ++good;
        dc.worst_hdop = std::max(dc.worst_hdop, static_cast<double>(g.hdop[*cell]));
      }
    }
    if (dc.samples == 0) dc.min_heard = 0;
    dc.localizable_share = dc.samples ? static_cast<double>(good) / static_cast<double>(dc.samples) : 0.0;
    result.doorways.push_back(dc);
  }
  return result;
}

}  // namespace sappo::planner
