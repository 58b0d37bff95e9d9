#include "room_search.hpp"

#include <nlopt.hpp>

#include <exception>
#include <new>
#include <random>
#include <stdexcept>

namespace sappo::planner::detail {
namespace {

// Runs one NLopt stage. NLopt reports a stage that stopped short (roundoff_limited,
// forced_stop, a generic failure) by throwing a runtime_error; the best points are tracked in
// `top` either way, so the search so far stands. Out of memory and an invalid argument (a bug)
// are no such stop and go on up.
template <class Stage>
void run_stage(Stage&& stage) {
  try {
    stage();
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const std::runtime_error& stopped) {
    static_cast<void>(stopped);  // the points found so far are the stage's result
  }
}

// Beacons of one room closer than this are treated as stacked and penalised.
constexpr double kMinSeparation_m = 0.25;

}  // namespace

std::vector<coverage::Beacon> RoomSearch::decode(const double* x, int k, int mains) const {
  std::vector<coverage::Beacon> beacons;
  beacons.reserve(static_cast<std::size_t>(k));
  for (int i = 0; i < k; ++i) {
    const double* b = x + static_cast<std::size_t>(i) * per_beacon_;
    beacons.push_back(space_for(i, mains, per_beacon_ == 3 ? b[2] : 0.0).beacon_at(b[0], b[1], plan_));
  }
  return beacons;
}

double RoomSearch::objective(const double* x, int k, int mains, TopPoints& top) {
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

TopPoints RoomSearch::run(int k, int mains, const TopPoints* fewer) {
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
  // Global stage over all k poses, then a local polish from the best few points found.
  run_stage([&] {
    nlopt::opt global(options_.global_algorithm.c_str(), static_cast<unsigned>(dims));
    global.set_lower_bounds(std::vector<double>(dims, 0.0));
    global.set_upper_bounds(std::vector<double>(dims, 1.0));
    global.set_max_objective(f, &ctx);
    global.set_maxeval(options_.global_evals_per_dim * static_cast<int>(dims));
    std::vector<double> x(dims, 0.5);
    double fx = 0.0;
    global.optimize(x, fx);
  });
  const auto starts = top.points();
  for (std::size_t s = 0; s < std::min<std::size_t>(3, starts.size()); ++s) {
    run_stage([&] {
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
    });
  }
  return top;
}

const CandidateSpace& RoomSearch::space_for(int slot, int mains, double arc_choice) const {
  const auto& set = slot < mains ? mains_spaces_ : spaces_;
  std::size_t s = std::min(set.size() - 1, static_cast<std::size_t>(arc_choice * static_cast<double>(set.size())));
  // An arc with no mains-reachable wall falls back to one that has.
  for (std::size_t t = 0; t < set.size() && set[s].empty(); ++t) s = (s + 1) % set.size();
  return set[s];
}

std::vector<std::vector<double>> RoomSearch::anchors(const std::vector<CandidateSpace>& set) const {
  std::vector<std::vector<double>> out;
  for (std::size_t s = 0; s < set.size(); ++s) {
    const auto& space = set[s];
    const double a = (static_cast<double>(s) + 0.5) / static_cast<double>(set.size());
    for (std::size_t i = 0; i < space.sites.size(); ++i) {
      const auto& site = space.sites[i];
      const int points =
          site.kind == MountSite::Kind::corner ? 1 : std::max(1, static_cast<int>(std::round(site.param_length / 1.0)));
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

void RoomSearch::seed_from_fewer(const TopPoints& fewer, int k, TopPoints& top) {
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

void RoomSearch::seed_combinations(int k, int mains, TopPoints& top) {
  const auto free_anchors = anchors(spaces_);
  const auto mains_anchors = mains > 0 ? anchors(mains_spaces_) : free_anchors;
  const std::size_t m = free_anchors.size();
  if (m == 0 || mains_anchors.empty()) return;
  const std::size_t kk = static_cast<std::size_t>(k);
  double combos = 1.0;
  for (std::size_t i = 0; i < kk; ++i)
    combos = combos * static_cast<double>(m - std::min(m, i)) / static_cast<double>(i + 1);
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

bool known_algorithm(const std::string& name) { return nlopt_algorithm_from_string(name.c_str()) >= 0; }

}  // namespace sappo::planner::detail
