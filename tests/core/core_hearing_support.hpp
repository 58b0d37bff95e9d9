// What the core's hearing tests share: the plan rounded as the robot's header has it, the
// distance to a region's edge, and the band and rate within which the core and the host may
// differ by line of sight.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "sappo/firmware_config/deployment.hpp"
#include "sappo/geometry/floorplan.hpp"
#include "sappo/geometry/plan_file.hpp"
#include "sappo/geometry/region.hpp"

namespace sappo::test {
namespace {

// Float carries 1e-7 of 50 m, 5 µm; the region's chords lie 0.09 mm inside the arcs; the core
// starts rays from a corner 0.1 mm towards the facing, the host 0.1 mm off a wall too.
constexpr double kBand_m = 0.001;
// Beyond the band, the robot's core and the host differ only through the walls' welding
// (the host joins rooms' copies of a wall within 1 mm, the core keeps the rooms' own edges) and
// the projection of a beacon onto its wall: a fraction of a millimetre where the rays start,
// a few millimetres at a shadow's edge ten times farther away than the furniture that casts
// it. Such differences stay under one verdict in this many (measured: 1 in 336 129 here,
// 3 in 4 995 573 over seeds 100 000-102 999, all within 13 mm of an edge).
constexpr long kVerdictsPerDifference = 100000;

// The plan as the robot's header has it (firmware_config/src/model.cpp): lengths to the
// millimetre, angles to the hundredth of a degree. Built directly: a rounded plan need not pass
// the loaders (a rounded obstacle flush against a slanted wall pokes 0.1 mm² out of its room).
double mm(double m) { return std::nearbyint(m * 1000.0) / 1000.0; }
double cdeg(double deg) { return std::nearbyint(deg * 100.0) / 100.0; }
geometry::Vec2 mm(geometry::Vec2 p) { return {mm(p.x), mm(p.y)}; }

geometry::FloorPlan as_headers(geometry::FloorPlan plan) {
  for (auto& room : plan.rooms) {
    for (auto& v : room.polygon) v = mm(v);
    for (auto& o : room.obstacles) {
      for (auto& v : o.polygon) v = mm(v);
      o.height_m = mm(o.height_m);
    }
  }
  for (auto& o : plan.openings) o.segment = {mm(o.segment.a), mm(o.segment.b)};
  plan.system.emitter_height_m = mm(plan.system.emitter_height_m);
  plan.system.emitter_cone_deg = cdeg(plan.system.emitter_cone_deg);
  plan.system.emitter_tilt_deg = cdeg(plan.system.emitter_tilt_deg);
  return plan;
}

std::vector<geometry::Beacon> as_headers(std::vector<geometry::Beacon> beacons) {
  for (auto& b : beacons) {
    b.x = mm(b.x);
    b.y = mm(b.y);
    b.z = mm(b.z);
    b.range_m = mm(b.range_m);
    b.yaw_deg = std::fmod(cdeg(b.yaw_deg), 360.0);
    b.arc_deg = cdeg(b.arc_deg);
    b.cone_deg = cdeg(b.cone_deg);
    b.tilt_deg = cdeg(b.tilt_deg);
  }
  return beacons;
}

double edge_distance(const geometry::Region& region, geometry::Vec2 p) {
  double best = 1e300;
  for (const auto& path : region.paths()) {
    for (std::size_t i = 0; i < path.size(); ++i) {
      best = std::min(best, geometry::distance_to_segment(
                                p, {geometry::from_fixed(path[i]), geometry::from_fixed(path[(i + 1) % path.size()])}));
    }
  }
  return region.empty() ? 1e300 : best;
}

// The scene's tables as the tool (double) and the robot (float) build them from its header.
struct Deployments {
  std::unique_ptr<firmware_config::HostDeployment> host = std::make_unique<firmware_config::HostDeployment>();
  std::unique_ptr<firmware_config::RobotDeployment> robot = std::make_unique<firmware_config::RobotDeployment>();
};
// Fails the test (and returns false) when either is refused.
bool build_deployments(const geometry::FloorPlan& floorplan, const std::vector<geometry::Beacon>& beacons,
                       const std::string& what, Deployments* out) {
  geometry::PlanFile plan;
  plan.floorplan = floorplan;
  plan.beacons = beacons;
  for (auto error : {firmware_config::build_deployment(plan, out->host.get()),
                     firmware_config::build_deployment(plan, out->robot.get())}) {
    if (error) {
      ADD_FAILURE() << what << ": " << error->str();
      return false;
    }
  }
  return true;
}

}  // namespace
}  // namespace sappo::test
