// Coverage maps read back through their sidecar transform (SPEC §9): what is drawn where the
// engine says it is, the same bytes every run, and the CLI's refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <set>

#include "buildings/buildings.hpp"
#include "pictures.hpp"
#include "sappo/render/maps.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

namespace fs = std::filesystem;
using render::Colour;

// Two rooms joined by a door, a beacon in each.
const Case& two_rooms() {
  static const Case c = [] {
    const auto plan = plan_from_json(
        {{"format", "sappo-floorplan"},
         {"version", 1},
         {"name", "Two rooms"},
         {"rooms",
          {{{"id", "west"}, {"polygon", {{0, 0}, {4, 0}, {4, 3}, {0, 3}}}},
           {{"id", "east wing"},
            {"name", "East wing"},
            {"polygon", {{4, 0}, {7, 0}, {7, 3}, {4, 3}}},
            {"obstacles",
             {{{"name", "cabinet"}, {"polygon", {{6.2, 2.4}, {7, 2.4}, {7, 3}, {6.2, 3}}}, {"height_m", 1.6}}}}}}},
         {"openings", {{{"id", "d"}, {"rooms", {"west", "east wing"}}, {"segment", {{4, 1}, {4, 2}}}}}}});
    auto beacons = beacons_from_json({{{"id", "W"}, {"room", "west"}, {"x", 0}, {"y", 0}, {"yaw_deg", 45}},
                                      {{"id", "E"}, {"room", "east wing"}, {"x", 7}, {"y", 0}, {"yaw_deg", 135}}},
                                     plan);
    return Case(plan, beacons);
  }();
  return c;
}

const Case& house() {
  static const Case c = [] {
    const auto plan = example_house();
    return Case(plan, example_beacons(plan));
  }();
  return c;
}

render::MapRenderer& renderer() {
  static render::MapRenderer r;
  return r;
}

render::RenderedMap draw(const Case& c, render::MapOptions options = {}) {
  auto map = renderer().render(c.scene, c.beacons, c.exact, c.grid, options);
  EXPECT_TRUE(map.ok()) << map.error;
  return map;
}

// A point whose neighbourhood the beacons hear alike (so that its whole pixel has one colour),
// clear of the labels.
bool settled(const Case& c, const render::RenderedMap& map, const Transform& t, Vec2 p, int k) {
  const double d = 0.06;
  for (const Vec2 q : {p, p + Vec2{d, 0}, p + Vec2{-d, 0}, p + Vec2{0, d}, p + Vec2{0, -d}}) {
    if (c.k(q) != k) return false;
  }
  return !in_any_label(map, t.pixel(p), 3);
}

TEST(RenderTopView, PixelsMatchTheEngineThroughTheSidecar) {
  const Case& c = two_beacon_room();
  const auto map = draw(c);
  const Transform t(map.sidecar_json);
  const Picture pic = decode(map.png);
  ASSERT_EQ(pic.width, map.image.width);
  const auto palette = render::map_palette();

  // Heard by both beacons: the palette colour for 2.
  int checked = 0;
  for (double y = 0.8; y < 3.6; y += 0.35) {
    for (double x = 1.0; x < 5.0; x += 0.35) {
      const Vec2 p{x, y};
      if (!settled(c, map, t, p, 2)) continue;
      const auto [col, row] = t.pixel(p);
      EXPECT_EQ(pic.at(col, row), palette.count[2]) << "at (" << x << ", " << y << "): " << to_text(pic.at(col, row));
      ++checked;
    }
  }
  EXPECT_GT(checked, 10);

  // In A's blind zone (0.75 m from it, well inside its 0.93 m), heard by B alone: not 2.
  const double bearing = geometry::deg_to_rad(68.0);
  const Vec2 blind{0.75 * std::cos(bearing), 0.75 * std::sin(bearing)};
  ASSERT_LT(geometry::distance(blind, c.beacons[0].position()), coverage::blind_radius(c.beacons[0], c.scene.system()));
  ASSERT_FALSE(c.scene.hears(c.beacons[0], blind));
  ASSERT_TRUE(settled(c, map, t, blind, 1));
  const auto [bc, br] = t.pixel(blind);
  EXPECT_NE(pic.at(bc, br), palette.count[2]);
  EXPECT_EQ(pic.at(bc, br), palette.count[1]) << to_text(pic.at(bc, br));

  // The middle of the north wall is wall colour; beyond the walls is background.
  const auto [wc, wr] = t.pixel({3.0, 4.0});
  EXPECT_EQ(pic.at(wc, wr), palette.wall) << to_text(pic.at(wc, wr));
  for (const Vec2 outside : {Vec2{-0.3, 2.0}, Vec2{3.0, -0.3}, Vec2{6.3, 3.0}, Vec2{2.0, 4.35}}) {
    const auto [oc, orow] = t.pixel(outside);
    EXPECT_EQ(pic.at(oc, orow), palette.background) << "at (" << outside.x << ", " << outside.y << ")";
  }
  // Just inside the wall the robot cannot go (0.20 m of robot radius).
  const auto [uc, ur] = t.pixel({3.0, 3.9});
  EXPECT_EQ(pic.at(uc, ur), palette.unreachable);
}

TEST(RenderTopView, ErrorLayerColoursLocalizablePointsByHdop) {
  const Case& c = two_beacon_room();
  render::MapOptions options;
  options.layer = render::Layer::error;
  const auto map = draw(c, options);
  const Transform t(map.sidecar_json);
  const Picture pic = decode(map.png);
  const auto& g = c.grid;
  const double hdop_max = c.scene.system().hdop_max;
  int localizable = 0, not_localizable = 0;
  for (int j = 2; j < g.grid.ny - 2; j += 7) {
    for (int i = 2; i < g.grid.nx - 2; i += 7) {
      // A cell whose 5 × 5 neighbourhood agrees, so that its pixel shows that cell's colour.
      const auto cell = g.at(g.grid.index(i, j));
      bool uniform = cell.navigable;
      for (int dj = -2; dj <= 2 && uniform; ++dj) {
        for (int di = -2; di <= 2 && uniform; ++di) {
          const auto o = g.at(g.grid.index(i + di, j + dj));
          uniform =
              o.navigable && o.localizable == cell.localizable && o.count == cell.count &&
              (!cell.localizable || render::hdop_colour(o.hdop, hdop_max) == render::hdop_colour(cell.hdop, hdop_max));
        }
      }
      const Vec2 p = g.grid.centre(i, j);
      if (!uniform || in_any_label(map, t.pixel(p), 3)) continue;
      const auto [col, row] = t.pixel(p);
      if (cell.localizable) {
        EXPECT_EQ(pic.at(col, row), render::hdop_colour(cell.hdop, hdop_max)) << "cell " << i << ", " << j;
        ++localizable;
      } else if (cell.count < 2) {
        EXPECT_EQ(pic.at(col, row), render::map_palette().few_beacons) << "cell " << i << ", " << j;
        ++not_localizable;
      }
    }
  }
  EXPECT_GT(localizable, 20);
  EXPECT_GT(not_localizable, 2);
}

TEST(RenderTopView, LabelsAreDrawnWhereTheyAreSaidToBe) {
  const Case& h = house();
  const auto map = draw(h);
  const Picture pic = decode(map.png);
  std::size_t rooms = 0, beacons = 0;
  for (const auto& box : map.labels) {
    ASSERT_GE(box.x0, 0);
    ASSERT_GE(box.y0, 0);
    ASSERT_LE(box.x1, pic.width);
    ASSERT_LE(box.y1, pic.height);
    int ink = 0;
    for (int r = box.y0; r < box.y1; ++r) {
      for (int col = box.x0; col < box.x1; ++col) {
        const Colour c = pic.at(col, r);
        // The letters are dark (black, or dark red for beacon ids) on a white halo.
        ink += 0.299 * c.r + 0.587 * c.g + 0.114 * c.b < 100.0 ? 1 : 0;
      }
    }
    EXPECT_GE(ink, 8) << "no text in the box of '" << box.text << "'";
    rooms += box.kind == render::LabelBox::Kind::room ? 1 : 0;
    beacons += box.kind == render::LabelBox::Kind::beacon ? 1 : 0;
  }
  EXPECT_EQ(rooms, 2 * h.scene.room_count());  // a name and a localizable share each
  EXPECT_EQ(beacons, h.beacons.size());
  const auto titles = std::count_if(map.labels.begin(), map.labels.end(),
                                    [](const auto& b) { return b.kind == render::LabelBox::Kind::title; });
  EXPECT_EQ(titles, 2);
}

TEST(RenderTopView, SameInputsGiveTheSameBytes) {
  const Case& h = house();
  render::MapOptions count, error, view;
  error.layer = render::Layer::error;
  view.view = render::View::perspective;
  view.width = 640;
  view.height = 480;
  // One renderer draws the three in turn; a fresh one (new GL context, new fonts) each alone,
  // in the opposite order: neither the run nor what the context drew before may matter.
  std::vector<render::RenderedMap> in_turn;
  for (const auto* o : {&count, &error, &view}) in_turn.push_back(draw(h, *o));
  const std::vector<const render::MapOptions*> reversed{&view, &error, &count};
  for (std::size_t k = 0; k < reversed.size(); ++k) {
    render::MapRenderer fresh;
    const auto alone = fresh.render(h.scene, h.beacons, h.exact, h.grid, *reversed[k]);
    ASSERT_TRUE(alone.ok()) << alone.error;
    const auto& first = in_turn[in_turn.size() - 1 - k];
    EXPECT_TRUE(first.png == alone.png) << "map " << k << " of the reversed order";
    EXPECT_EQ(first.sidecar_json, alone.sidecar_json);
  }
}

TEST(RenderTopView, SidecarFollowsTheScale) {
  const Case& c = two_beacon_room();
  render::MapOptions options;
  options.px_per_m = 80;
  const auto map = draw(c, options);
  const auto j = nlohmann::json::parse(map.sidecar_json);
  EXPECT_EQ(j.at("px_per_m").get<double>(), 80.0);
  EXPECT_EQ(j.at("width").get<int>(), map.image.width);
  EXPECT_EQ(j.at("height").get<int>(), map.image.height);
  const Transform t(map.sidecar_json);
  const auto palette = render::map_palette();
  const auto [wc, wr] = t.pixel({0.0, 2.0});  // the west wall
  EXPECT_EQ(decode(map.png).at(wc, wr), palette.wall);
}

TEST(RenderTopView, RoomMapShowsOneRoom) {
  const Case& c = two_rooms();
  render::MapOptions options;
  options.room = 1;
  options.px_per_m = 100;
  options.layer = render::Layer::error;
  const auto map = draw(c, options);
  std::vector<std::string> rooms;
  for (const auto& b : map.labels) {
    if (b.kind == render::LabelBox::Kind::room) rooms.push_back(b.text);
  }
  ASSERT_EQ(rooms.size(), 2u);  // its name and its localizable share
  EXPECT_EQ(rooms[0], "East wing");
  // The west room's wall at x = 0 lies outside the picture: 3 m of room and margins at 100 px/m.
  const Transform t(map.sidecar_json);
  EXPECT_LT(t.pixel({0.0, 1.0}).first, 0);
  EXPECT_EQ(decode(map.png).at(t.pixel({7.0, 1.5}).first, t.pixel({7.0, 1.5}).second), render::map_palette().wall);
}

// A room map of a building is a crop: the ids it shows are those of the beacons whose symbol
// it shows, every one of them, and no leader runs off the picture to a beacon it does not show.
TEST(RenderTopView, RoomMapOfABuildingLabelsTheBeaconsItShowsAndNoOthers) {
  const auto plan = plan_from_json(buildings::grid_building(9, 3));
  nlohmann::json list = nlohmann::json::array();
  for (int k = 0; k < 9; ++k) {
    const double x = 3.0 * (k % 3), y = 3.0 * (k / 3);
    const std::string room = "r" + std::to_string(k), id = "B" + std::to_string(k);
    list.push_back({{"id", id + "s"}, {"room", room}, {"x", x + 0.5}, {"y", y}, {"yaw_deg", 90}});
    list.push_back({{"id", id + "e"}, {"room", room}, {"x", x + 3.0}, {"y", y + 0.5}, {"yaw_deg", 180}});
    list.push_back({{"id", id + "n"}, {"room", room}, {"x", x + 0.8}, {"y", y + 3.0}, {"yaw_deg", 270}});
  }
  const Case c(plan, beacons_from_json(list, plan));
  render::MapOptions options;
  options.room = 4;  // the middle one
  options.px_per_m = 100;
  const auto map = draw(c, options);
  const Transform t(map.sidecar_json);
  const auto image = decode(map.png);
  std::set<std::string> labelled;
  for (const auto& b : map.labels) {
    if (b.kind != render::LabelBox::Kind::beacon) continue;
    labelled.insert(b.text);
    const auto beacon = std::find_if(c.beacons.begin(), c.beacons.end(), [&](const auto& x) { return x.id == b.text; });
    ASSERT_NE(beacon, c.beacons.end()) << b.text;
    const auto [col, row] = t.pixel(beacon->position());
    EXPECT_TRUE(col >= 0 && col < image.width && row >= 0 && row < image.height)
        << b.text << " is labelled, but its symbol at (" << col << ", " << row << ") is off the picture";
  }
  // The room's own beacons and the neighbours' whose symbols lie on the crop.
  for (const std::string id : {"B4s", "B4e", "B4n", "B3e", "B1n"}) EXPECT_TRUE(labelled.count(id)) << id;
  EXPECT_LT(labelled.size(), c.beacons.size() / 2);
}

TEST(RenderPerspective, ImageOfTheRequestedSizeWithContent) {
  const Case& h = two_rooms();
  render::MapOptions options;
  options.view = render::View::perspective;
  options.width = 480;
  options.height = 360;
  const auto map = draw(h, options);
  const Picture pic = decode(map.png);
  EXPECT_EQ(pic.width, 480);
  EXPECT_EQ(pic.height, 360);
  std::size_t drawn = 0;
  for (int r = 0; r < pic.height; ++r) {
    for (int c = 0; c < pic.width; ++c) drawn += pic.at(c, r) == render::map_palette().background ? 0 : 1;
  }
  EXPECT_GT(drawn, static_cast<std::size_t>(pic.width * pic.height) / 4);
  const auto j = nlohmann::json::parse(map.sidecar_json);
  EXPECT_EQ(j.at("view"), "3d");
  EXPECT_EQ(j.at("clip_from_world").size(), 4u);
}

TEST(RenderOptions, RejectedWithTheFieldNamed) {
  geometry::FieldError error;
  render::MapOptions o;
  EXPECT_TRUE(o.IsValid(&error));
  o.px_per_m = 0;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_EQ(error.field, "px_per_m");
  o = {};
  o.supersample = 9;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_EQ(error.field, "supersample");
  o = {};
  o.font_dir = "/nonexistent-fonts";
  const Case& c = two_beacon_room();
  render::MapRenderer r;
  const auto map = r.render(c.scene, c.beacons, c.exact, c.grid, o);
  EXPECT_EQ(map.failure, render::RenderedMap::Failure::font);
  EXPECT_NE(map.error.find("/nonexistent-fonts/DejaVuSans.ttf"), std::string::npos) << map.error;
  EXPECT_NE(map.error.find("fonts-dejavu-core"), std::string::npos) << map.error;
}

TEST(RenderPlanMaps, EveryFileNamedAndDecodable) {
  const Case& c = two_rooms();
  render::PlanMapOptions options;
  options.width_3d = 320;
  options.height_3d = 240;
  const auto maps = render::render_plan_maps(c.scene, c.beacons, c.exact, c.grid, options);
  ASSERT_TRUE(maps.ok()) << maps.error;
  std::vector<std::string> names;
  for (const auto& f : maps.files) names.push_back(f.name);
  const std::vector<std::string> expected{
      "house_count.png", "house_count.json", "house_error.png", "house_error.json",   "house_3d.png",
      "house_3d.json",   "room_west.png",    "room_west.json",  "room_east_wing.png", "room_east_wing.json"};
  EXPECT_EQ(names, expected);
  for (const auto& f : maps.files) {
    if (f.name.ends_with(".png"))
      EXPECT_GT(decode(f.bytes).width, 100) << f.name;
    else
      EXPECT_TRUE(nlohmann::json::accept(f.bytes)) << f.name;
  }
  EXPECT_EQ(maps.named_bytes().size(), maps.files.size());
}

// --- the command line ---

struct Files {
  std::string dir = temp_dir("render");
  std::string plan = dir + "/room.json";
  std::string beacons = dir + "/room.beacons.json";
  Files() {
    write_file(plan, R"({"format": "sappo-floorplan", "version": 1, "name": "Small",
      "rooms": [{"id": "r", "polygon": [[0, 0], [4, 0], [4, 3], [0, 3]]}]})");
    write_file(beacons, R"({"format": "sappo-beacons", "version": 1,
      "beacons": [{"id": "A", "room": "r", "x": 0, "y": 0, "yaw_deg": 45},
                  {"id": "B", "room": "r", "x": 4, "y": 0, "yaw_deg": 135}]})");
  }
  ~Files() { fs::remove_all(dir); }
  std::vector<std::string> outputs() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir + "/out")) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }
};

TEST(RenderCli, WritesThePictureAndItsSidecar) {
  Files f;
  fs::create_directories(f.dir + "/out");
  const auto r =
      run_sappo({"render", f.plan, "--beacons", f.beacons, "-o", f.dir + "/out/map.png", "--layer", "error"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(f.outputs(), (std::vector<std::string>{"map.json", "map.png"}));
  const auto png = read_file(f.dir + "/out/map.png");
  const auto sidecar = nlohmann::json::parse(read_file(f.dir + "/out/map.json"));
  EXPECT_EQ(sidecar.at("px_per_m").get<double>(), 50.0);
  EXPECT_EQ(decode(png).width, sidecar.at("width").get<int>());

  // Again, with llvmpipe on one thread: the same bytes.
  ::setenv("LP_NUM_THREADS", "1", 1);
  const auto again =
      run_sappo({"render", f.plan, "--beacons", f.beacons, "-o", f.dir + "/out/again.png", "--layer", "error"});
  ::unsetenv("LP_NUM_THREADS");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_TRUE(read_file(f.dir + "/out/again.png") == png);
}

TEST(RenderCli, BadFlagsAndPathsAreUsageErrorsThatWriteNothing) {
  Files f;
  fs::create_directories(f.dir + "/out");
  fs::create_directories(f.dir + "/out/taken.png");  // a directory where the picture would go
  const std::string ok = f.dir + "/out/map.png";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"-o", f.dir + "/missing/map.png"}, "does not exist"},
      {{"-o", f.plan + "/map.png"}, "does not exist"},  // under a regular file
      {{"-o", f.dir + "/out/taken.png"}, "is a directory"},
      {{"-o", "/proc/map.png"}, "cannot be written"},
      {{"-o", f.dir + "/out/map.jpg"}, "FILE.png"},
      {{"-o", ok, "--layer", "colour"}, "--layer"},
      {{"-o", ok, "--view", "side"}, "--view"},
      {{"-o", ok, "--px-per-m", "0"}, "--px-per-m"},
      {{"-o", ok, "--px-per-m", "-50"}, "--px-per-m"},
      {{"-o", ok, "--px-per-m", "100000"}, "--px-per-m"},
      {{"-o", ok, "--px-per-m", "many"}, "px-per-m"},
      {{"-o", ok, "--view", "3d", "--width", "10"}, "--width"},
      {{"-o", ok, "--view", "3d", "--layer", "error"}, "--layer"},
      {{"-o", ok, "--width", "800"}, "--width"},
      {{"-o", ok, "--font-dir", f.dir}, "fonts-dejavu-core"},
      {{"-o", f.dir + "/room.png"}, "would overwrite the input"},  // room.json is the floor plan
  };
  for (const auto& [extra, message] : cases) {
    std::vector<std::string> args{"render", f.plan, "--beacons", f.beacons};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = run_sappo(args);
    std::string shown;
    for (const auto& a : extra) shown += a + " ";
    EXPECT_EQ(r.exit_code, 2) << shown << "\n" << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << shown << "\n" << r.err;
    EXPECT_EQ(f.outputs(), std::vector<std::string>{"taken.png"}) << shown;
  }
  EXPECT_FALSE(fs::exists("/proc/map.png"));
  EXPECT_FALSE(fs::exists(f.dir + "/room.png"));
  EXPECT_NE(read_file(f.plan).find("sappo-floorplan"), std::string::npos);
}

}  // namespace
}  // namespace sappo::test
