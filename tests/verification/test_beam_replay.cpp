// `sappo simulate --model beam` and `sappo verify --model beam` end to end: a noiseless beam
// log of the example house (its example beacons, stations on a 0.25 m grid) replayed through
// the robot's core, which now hears by the beam too. Every burst the tool calls localizable
// (positions.csv's plan_localizable) must be fixed within a millimetre, but for the two ways the
// core is knowingly more cautious than SPEC §3's definition, each checked here at the point:
//
// - ambiguous: the mirror root lies off the house's navigable region by less than the core's
//   mirror_navigable_tolerance_m (a noisy true root near a wall lies there too), or is unheard
//   but heard that far from it (the mirror lock's margin, docs/firmware.md §5.4), so the core
//   keeps both where the definition dismisses the mirror;
// - poor_geometry: SPEC §3's HDOP at the truth within 2 % of hdop_max (the core's HDOP counts
//   the transducers' apothems, the definition the centres).
//
// The same log replayed by a core that hears by the sector loses fixes: what the beam gives.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "sappo/core/localizer.hpp"
#include "sappo/coverage/localizable.hpp"
#include "sappo/coverage/scene.hpp"
#include "sappo/firmware_config/deployment.hpp"
#include "sappo/geometry/io.hpp"
#include "sappo/geometry/plan_file.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

namespace fs = std::filesystem;

struct Row {
  std::string status;
  double truth_x = 0, truth_y = 0;
  double error_m = -1;  // -1: no fix
  bool localizable = false;
};

// positions.csv: robot,cycle,t_s,status,x,y,hdop,used,room,truth_x,truth_y,error_m,plan_localizable,settled
std::vector<Row> read_positions(const std::string& path) {
  std::vector<Row> rows;
  std::istringstream in(read_file(path));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) f.push_back(cell);
    if (f.size() < 13) continue;
    Row r;
    r.status = f[3];
    r.truth_x = std::stod(f[9]);
    r.truth_y = std::stod(f[10]);
    r.error_m = f[11].empty() ? -1.0 : std::stod(f[11]);
    r.localizable = f[12] == "1";
    rows.push_back(r);
  }
  return rows;
}

class BeamReplay : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(temp_dir("beam-replay"));
    const auto s = run_sappo({"simulate", example_path("house.json"), "--beacons", example_path("house.beacons.json"),
                              "--model", "beam", "--path", "grid:0.25", "--bursts", "1", "--noiseless", "-o",
                              *dir_ + "/beam.csv", "--quiet"});
    ASSERT_EQ(s.exit_code, 0) << s.err;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  // verify the beam log with the core hearing by `model`; positions.csv's rows.
  static std::vector<Row> verify(const std::string& model) {
    const std::string out = *dir_ + "/" + model;
    fs::create_directories(out);
    const auto v =
        run_sappo({"verify", example_path("house.json"), "--beacons", example_path("house.beacons.json"), "--model",
                   model, "--log", *dir_ + "/beam.csv", "--truth", *dir_ + "/beam.truth.csv", "--json", "-o", out});
    EXPECT_EQ(v.exit_code, 0) << v.err;
    return read_positions(out + "/positions.csv");
  }
  static std::string* dir_;
};
std::string* BeamReplay::dir_ = nullptr;

TEST_F(BeamReplay, EveryBurstTheToolLocalizesIsFixedExactlyButWhereTheCoreIsKnowinglyCautious) {
  const std::vector<Row> rows = verify("beam");
  geometry::PlanFile plan;
  auto house = geometry::load_floorplan(example_path("house.json"));
  ASSERT_TRUE(house.ok()) << house.error->str();
  plan.floorplan = *house.value;
  plan.floorplan.system.hearing_model = geometry::HearingModel::beam;
  auto beacons = geometry::load_beacons(example_path("house.beacons.json"), plan.floorplan);
  ASSERT_TRUE(beacons.ok()) << beacons.error->str();
  plan.beacons = *beacons.value;
  const coverage::Scene scene(plan.floorplan);
  auto core = std::make_unique<firmware_config::HostDeployment>();
  ASSERT_FALSE(firmware_config::build_deployment(plan, core.get()));
  const core::LocalizerOptions<double> options = firmware_config::localizer_options(plan);
  long localizable = 0, exact = 0, cautious_mirror = 0, cautious_hdop = 0;
  for (const Row& r : rows) {
    if (!r.localizable) continue;
    ++localizable;
    if (r.status == "ok" && r.error_m >= 0.0 && r.error_m <= 1e-3) {
      ++exact;
      continue;
    }
    const geometry::Vec2 p{r.truth_x, r.truth_y};
    std::vector<int> hearing;
    for (std::size_t b = 0; b < plan.beacons.size(); ++b) {
      if (scene.hears(plan.beacons[b], p)) hearing.push_back(static_cast<int>(b));
    }
    const int n = static_cast<int>(hearing.size());
    if (r.status == "ambiguous") {
      const auto mirror = coverage::mirror_image(p, plan.beacons, hearing.data(), n);
      ASSERT_TRUE(mirror) << "ambiguous at (" << p.x << ", " << p.y << ") with beacons off one line";
      // The core's margin (roots.hpp possible_near): the mirror, or a point 10 cm from it, heard
      // by every hearing beacon; and it, or such a point, on the navigable region.
      const double r0 = options.mirror_navigable_tolerance_m;
      auto heard_at = [&](geometry::Vec2 q) {
        bool all = true;
        for (int b : hearing) all = all && scene.hears(plan.beacons[static_cast<std::size_t>(b)], q);
        return all;
      };
      bool heard = heard_at(*mirror);
      bool near_navigable = core->navigable({mirror->x, mirror->y}, r0);
      for (int k = 0; k < 8; ++k) {
        const geometry::Vec2 q{mirror->x + r0 * std::cos(k * 0.7853981633974483),
                               mirror->y + r0 * std::sin(k * 0.7853981633974483)};
        heard = heard || heard_at(q);
        near_navigable = near_navigable || core->navigable({q.x, q.y}, 0.0);
      }
      EXPECT_TRUE(heard && near_navigable)
          << "ambiguous at (" << p.x << ", " << p.y << "): mirror (" << mirror->x << ", " << mirror->y << ") heard "
          << heard << ", within the tolerance " << near_navigable;
      cautious_mirror += heard && near_navigable;
      continue;
    }
    if (r.status == "poor_geometry") {
      const double hdop = coverage::hdop_at(p, plan.beacons, hearing.data(), n, plan.floorplan.system.emitter_height_m);
      EXPECT_GE(hdop, 0.98 * plan.floorplan.system.hdop_max) << "poor geometry at (" << p.x << ", " << p.y << ")";
      cautious_hdop += hdop >= 0.98 * plan.floorplan.system.hdop_max;
      continue;
    }
    ADD_FAILURE() << r.status << " at (" << p.x << ", " << p.y << "), error " << r.error_m << " m";
  }
  EXPECT_GT(localizable, 700);
  EXPECT_LE(cautious_mirror + cautious_hdop, localizable / 50);
  std::cout << localizable << " bursts the tool localizes under the beam: " << exact << " fixed within 1 mm, "
            << cautious_mirror << " ambiguous by the core's mirror tolerance, " << cautious_hdop
            << " poor geometry within 2 % of hdop_max\n";
}

TEST_F(BeamReplay, ACoreThatHearsByTheSectorLosesFixesTheBeamGives) {
  long beam = 0, sector = 0, infeasible = 0;
  for (const Row& r : verify("beam")) beam += r.status == "ok" && r.error_m >= 0.0 && r.error_m <= 1e-3;
  for (const Row& r : verify("sector")) {
    sector += r.status == "ok" && r.error_m >= 0.0 && r.error_m <= 1e-3;
    infeasible += r.status == "no_feasible_root";
  }
  // Readings from beacons the sector says cannot hear: roots outside their arcs refused.
  EXPECT_GT(beam - sector, 10);
  EXPECT_GT(infeasible, 10);
  std::cout << "exact fixes from the beam log: " << beam << " by a beam core, " << sector << " by a sector core ("
            << infeasible << " without a feasible root)\n";
}

}  // namespace
}  // namespace sappo::test
