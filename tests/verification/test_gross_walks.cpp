// Never a usable fix metres off (issue 34): random walks through the example house, simulated
// with every effect of the seed (jitter, late detections, wall echoes, lost replies), replayed
// under every filter in the tool's double and the robot's float. No usable fix may be more than
// kGross_m from the truth, anywhere the robot goes (where the plan localizes it or not); and the
// share of the cycles usable where the plan localizes the robot must stay what it was before the
// core learnt to withhold such fixes, so that nothing is "fixed" by refusing fixes.
//
// The seeds were picked before any of them was run, and no tuning has seen them (the rules were
// worked out on seeds 5021, 6001-6040 and 7101, then on the three long runs before this one,
// 9001-9100, 9101-9200 and 9201-9300, which found a fault each; docs/verify.md). CI runs
// kCiWalks walks of kCiDuration_s per layout; SAPPO_LONG_RUN=1 runs the long run (kLongWalks
// of 600 s each, seeds 9301-9400: no gross fix on any of its 400 walks).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "gross_support.hpp"
#include "sappo/coverage/coverage.hpp"
#include "sappo/coverage/scene.hpp"
#include "sappo/verification/simulate.hpp"

namespace sappo::test {
namespace {

namespace vf = verification;

constexpr int kCiWalks = 12;
constexpr double kCiDuration_s = 300.0;
constexpr std::uint64_t kCiFirstSeed = 8001;
constexpr int kLongWalks = 100;
constexpr std::uint64_t kLongFirstSeed = 9301;

bool long_run() {
  const char* v = std::getenv("SAPPO_LONG_RUN");
  return v && std::string(v) == "1";
}

// Over the walks of one layout: gross errors by filter and precision, and the cycles where
// the plan localizes the truth with the usable ones among them (filter none, double).
struct Tally {
  int walks = 0;
  long cycles = 0, fixes = 0, gross = 0;
  double worst_m = 0.0;
  std::string worst;
  long localizable = 0, usable_localizable = 0;
  double usable_share() const {
    return localizable ? static_cast<double>(usable_localizable) / static_cast<double>(localizable) : 0.0;
  }
};

void walk(const geometry::PlanFile& plan, const coverage::Scene& scene, std::uint64_t seed, double duration_s,
          Tally* tally) {
  vf::SimulationOptions options;
  options.seed = seed;
  const auto sim = vf::simulate(scene, plan, vf::random_walk(scene, 0.3, duration_s, seed), options);
  ASSERT_TRUE(sim.ok()) << sim.error->str();
  const std::vector<vf::PathPoint>& truth = sim.value->truth;
  auto truth_at = [&truth](const CycleFix& f) { return vf::path_at(truth, f.t_s); };
  // Where the plan localizes the truth: the point evaluation (SPEC §3) at each cycle's truth.
  std::map<long long, bool> localizable;
  ++tally->walks;
  for (const bool robot : {false, true}) {
    for (const core::RangeFilter filter : every_filter()) {
      // The robot's float on the filters a robot runs most, the tool's double on every one.
      if (robot && filter != core::RangeFilter::kNone && filter != core::RangeFilter::kMotion) continue;
      const std::vector<CycleFix> fixes =
          robot ? replay_float(plan, sim.value->log, filter) : replay_double(plan, sim.value->log, filter);
      const Gross g = gross_errors(fixes, truth_at);
      tally->fixes += g.fixes;
      tally->gross += g.gross;
      if (g.worst_m > tally->worst_m) {
        tally->worst_m = g.worst_m;
        tally->worst = "seed " + std::to_string(seed) + ", filter " + firmware_config::filter_name(filter) +
                       (robot ? ", float: " : ", double: ") + g.worst;
      }
      if (robot || filter != core::RangeFilter::kNone) continue;
      tally->cycles += static_cast<long>(fixes.size());
      for (const CycleFix& f : fixes) {
        auto it = localizable.find(f.cycle);
        if (it == localizable.end()) {
          const vf::PathPoint at = truth_at(f);
          it = localizable.emplace(f.cycle, coverage::coverage_at(scene, plan.beacons, {at.x, at.y}).localizable).first;
        }
        tally->localizable += it->second;
        tally->usable_localizable += it->second && f.usable;
      }
    }
  }
}

struct WalkLayout {
  const char* name;
  // The share of the cycles usable where the plan localizes, filter none, before the core
  // withheld unresolved mirror roots and echo pairs: the old core (04db7a3) through `sappo
  // simulate` and `sappo verify` on the same walks, CI's and the long run's (docs/verify.md).
  // The new one may give up to kShareSlack less: verify's plan_localizable and the point
  // evaluation here differ at the edge of the localizable floor by that much.
  double share_before_ci, share_before_long;
};
constexpr double kShareSlack = 0.005;
void PrintTo(const WalkLayout& l, std::ostream* os) { *os << l.name; }

class GrossWalks : public ::testing::TestWithParam<WalkLayout> {};

TEST_P(GrossWalks, NoUsableFixIsMoreThanAQuarterMetreOffAndNoneIsWithheldToGetThere) {
  const geometry::PlanFile plan = layout(GetParam().name);
  ASSERT_FALSE(plan.beacons.empty());
  const coverage::Scene scene(plan.floorplan);
  const bool full = long_run();
  const int walks = full ? kLongWalks : kCiWalks;
  const std::uint64_t first = full ? kLongFirstSeed : kCiFirstSeed;
  Tally tally;
  for (int i = 0; i < walks; ++i)
    walk(plan, scene, first + static_cast<std::uint64_t>(i), full ? 600.0 : kCiDuration_s, &tally);
  std::printf(
      "[ gross    ] %s: %d walks, %ld cycles, %ld usable fixes replayed (every filter, double; none and "
      "motion, float), %ld gross; usable where the plan localizes %.4f (%ld of %ld)\n",
      GetParam().name, tally.walks, tally.cycles, tally.fixes, tally.gross, tally.usable_share(),
      tally.usable_localizable, tally.localizable);
  EXPECT_EQ(tally.gross, 0) << "the worst: " << tally.worst;
  ASSERT_GT(tally.localizable, 0);
  const double before = full ? GetParam().share_before_long : GetParam().share_before_ci;
  EXPECT_GE(tally.usable_share(), before - kShareSlack) << tally.usable_localizable << " of " << tally.localizable;
}

INSTANTIATE_TEST_SUITE_P(Layouts, GrossWalks,
                         ::testing::Values(WalkLayout{"example", 0.8889, 0.8798}, WalkLayout{"rooms", 0.8908, 0.8879},
                                           WalkLayout{"house", 0.8817, 0.8827}, WalkLayout{"budget", 0.8760, 0.8684}),
                         [](const ::testing::TestParamInfo<WalkLayout>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace sappo::test
