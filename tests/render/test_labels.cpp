// Labels on crowded maps: generated houses of small rooms with beacons in corners and back to
// back on shared walls, drawn from above at two scales and in 3D. No label may cover another
// or a beacon's symbol, every beacon keeps its id, and an id moved away from its beacon is tied
// back to it by a leader line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "pictures.hpp"
#include "random.hpp"
#include "sappo/render/maps.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

using render::LabelBox;
using render::MarkBox;

struct PixelBox {
  int x0, y0, x1, y1;
};
PixelBox of(const LabelBox& b) { return {b.x0, b.y0, b.x1, b.y1}; }
PixelBox of(const MarkBox& b) { return {b.x0, b.y0, b.x1, b.y1}; }

// Rows two boxes share (0 when apart or touching along an edge), likewise columns.
int shared_rows(PixelBox a, PixelBox b) { return std::max(0, std::min(a.y1, b.y1) - std::max(a.y0, b.y0)); }
int shared_columns(PixelBox a, PixelBox b) { return std::max(0, std::min(a.x1, b.x1) - std::max(a.x0, b.x0)); }
bool overlap(PixelBox a, PixelBox b) { return shared_rows(a, b) > 0 && shared_columns(a, b) > 0; }
double gap(PixelBox a, PixelBox b) {
  const int dx = std::max({0, b.x0 - a.x1, a.x0 - b.x1}), dy = std::max({0, b.y0 - a.y1, a.y0 - b.y1});
  return std::hypot(dx, dy);
}
bool near_box(PixelBox b, double x, double y, double slack) {
  return x >= b.x0 - slack && x <= b.x1 + slack && y >= b.y0 - slack && y <= b.y1 + slack;
}

// A row of rooms 1.2-3 m wide, one or two deep, each with beacons in two to four of its
// corners facing in, pairs back to back on the walls two rooms share, a piece of furniture,
// and names of every length.
Case crowded_house(std::uint64_t seed) {
  PortableRandom rng(seed);
  const int columns = rng.integer(2, 4), rows = rng.integer(1, 2);
  std::vector<double> xs{0.0}, ys{0.0};
  for (int i = 0; i < columns; ++i) xs.push_back(xs.back() + rng.uniform(1.2, 3.0));
  for (int j = 0; j < rows; ++j) ys.push_back(ys.back() + rng.uniform(1.2, 3.0));
  const char* names[] = {"WC", "Hall", "Bedroom", "Laundry and boiler room", "Office", "Kid's room upstairs"};
  nlohmann::json rooms = nlohmann::json::array(), beacons = nlohmann::json::array();
  int next = 1;
  auto beacon = [&](const std::string& room, double x, double y, double yaw) {
    beacons.push_back({{"id", "B" + std::to_string(next++)}, {"room", room}, {"x", x}, {"y", y}, {"yaw_deg", yaw}});
  };
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < columns; ++i) {
      const std::string id = "r" + std::to_string(i) + "_" + std::to_string(j);
      const double x0 = xs[i], x1 = xs[i + 1], y0 = ys[j], y1 = ys[j + 1];
      nlohmann::json room{
          {"id", id}, {"name", names[rng.integer(0, 5)]}, {"polygon", {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}}};
      const double ox = rng.uniform(x0 + 0.3, x1 - 0.7), oy = rng.uniform(y0 + 0.3, y1 - 0.7);
      room["obstacles"] = {{{"name", "box"},
                            {"polygon", {{ox, oy}, {ox + 0.4, oy}, {ox + 0.4, oy + 0.4}, {ox, oy + 0.4}}},
                            {"height_m", rng.uniform(0.5, 2.4)}}};
      rooms.push_back(room);
      const struct { double x, y, yaw; } corners[] = {{x0, y0, 45}, {x1, y0, 135}, {x1, y1, 225}, {x0, y1, 315}};
      const int start = rng.integer(0, 3), count = rng.integer(2, 4);
      for (int k = 0; k < count; ++k) {
        const auto& c = corners[(start + k) % 4];
        beacon(id, c.x, c.y, c.yaw);
      }
      // Back to back with the neighbour to the east, at one point of the wall they share.
      if (i + 1 < columns && rng.uniform() < 0.7) {
        const double y = rng.uniform(y0 + 0.2, y1 - 0.2);
        beacon(id, x1, y, 180);
        beacon("r" + std::to_string(i + 1) + "_" + std::to_string(j), x1, y, 0);
      }
    }
  }
  const auto plan =
      plan_from_json({{"format", "sappo-floorplan"}, {"version", 1}, {"name", "Crowded"}, {"rooms", rooms}});
  auto placed = beacons_from_json(beacons, plan);
  return Case(plan, placed);
}

// `complete`: every beacon keeps its id and every room its name (at the default scale; a map
// drawn smaller than its labels may drop some, but never overlap them).
void expect_tidy(const Case& c, const render::RenderedMap& map, const std::string& what, bool complete) {
  SCOPED_TRACE(what);
  const auto& labels = map.labels;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    for (std::size_t j = i + 1; j < labels.size(); ++j) {
      // A room's share is drawn just under its name, their halos touching.
      const bool name_and_share = j == i + 1 && labels[i].kind == LabelBox::Kind::room &&
                                  labels[j].kind == LabelBox::Kind::room &&
                                  shared_rows(of(labels[i]), of(labels[j])) <= 4;
      if (name_and_share) continue;
      EXPECT_FALSE(overlap(of(labels[i]), of(labels[j])))
          << "'" << labels[i].text << "' covers '" << labels[j].text << "'";
    }
    for (const auto& mark : map.marks) {
      EXPECT_FALSE(overlap(of(labels[i]), of(mark))) << "'" << labels[i].text << "' covers beacon " << mark.beacon;
    }
  }
  std::size_t ids = 0;
  for (const auto& label : labels) {
    if (label.kind != LabelBox::Kind::beacon) continue;
    ++ids;
    const auto mark =
        std::find_if(map.marks.begin(), map.marks.end(), [&](const MarkBox& m) { return m.beacon == label.text; });
    ASSERT_NE(mark, map.marks.end()) << "no mark for " << label.text;
    if (gap(of(label), of(*mark)) > 12.0) {
      ASSERT_TRUE(label.leader.has_value())
          << label.text << " is " << gap(of(label), of(*mark)) << " px from its beacon";
    }
    if (label.leader) {
      EXPECT_TRUE(near_box(of(*mark), label.leader->x0, label.leader->y0, 12.0))
          << label.text << "'s leader starts elsewhere";
      EXPECT_TRUE(near_box(of(label), label.leader->x1, label.leader->y1, 1.0))
          << label.text << "'s leader ends elsewhere";
    }
  }
  if (!complete) return;
  EXPECT_EQ(ids, c.beacons.size()) << "a beacon lost its id";
  for (const auto& room : c.scene.plan().rooms) {
    const std::string name = room.name.empty() ? room.id : room.name;
    EXPECT_TRUE(std::any_of(labels.begin(), labels.end(),
                            [&](const LabelBox& b) { return b.kind == LabelBox::Kind::room && b.text == name; }))
        << "room " << room.id << " lost its name";
  }
  EXPECT_EQ(map.marks.size(), c.beacons.size());
}

TEST(RenderLabels, CrowdedHousesKeepEveryLabelClear) {
  render::MapRenderer renderer;
  for (std::uint64_t seed = 801; seed <= 812; ++seed) {
    const Case c = crowded_house(seed);
    for (const double scale : {50.0, 22.0}) {
      render::MapOptions o;
      o.px_per_m = scale;
      const auto map = renderer.render(c.scene, c.beacons, c.exact, c.grid, o);
      ASSERT_TRUE(map.ok()) << map.error;
      expect_tidy(c, map, "seed " + std::to_string(seed) + ", top view at " + std::to_string(scale) + " px/m",
                  scale >= 50.0);
    }
    render::MapOptions o;
    o.view = render::View::perspective;
    o.width = 800;
    o.height = 600;
    const auto map = renderer.render(c.scene, c.beacons, c.exact, c.grid, o);
    ASSERT_TRUE(map.ok()) << map.error;
    expect_tidy(c, map, "seed " + std::to_string(seed) + ", 3D view", true);
  }
}

// The legend names the blind zone only when some beacon has one: under the beam model's
// defaults none has.
TEST(RenderLabels, TheLegendListsABlindZoneOnlyWhereThereIsOne) {
  render::MapRenderer renderer;
  auto legend_says = [&](const std::string& model) {
    geometry::FloorPlan plan = two_beacon_room().scene.plan();
    plan.system.hearing_model = *geometry::hearing_model_named(model);
    const Case c(plan, two_beacon_room().beacons);
    const auto map = renderer.render(c.scene, c.beacons, c.exact, c.grid, {});
    EXPECT_TRUE(map.ok()) << map.error;
    return std::any_of(map.labels.begin(), map.labels.end(),
                       [](const LabelBox& b) { return b.text.find("blind zone") != std::string::npos; });
  };
  EXPECT_TRUE(legend_says("sector"));
  EXPECT_FALSE(legend_says("beam"));
}

}  // namespace
}  // namespace sappo::test
