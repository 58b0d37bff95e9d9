// Homes from anywhere (issue 30) that are homes: taken by every command, with what cannot be
// used left out and listed, names shown escaped and cut, an unused gigabyte never loaded, and
// an export that copies what it does not change, replaces its own beacons wherever they sit and
// refuses a plan made for another home.
#include <gtest/gtest.h>
#include <zip.h>

#include <filesystem>

#include <pugixml.hpp>

#include "hostile_homes.hpp"
#include "sappo/geometry/io.hpp"
#include "sappo/geometry/plan_file.hpp"

namespace sappo::test {
namespace {

using namespace hostile;
namespace fs = std::filesystem;

std::string two_rooms_home() {
  return home(two_rooms(piece("Door", 305, 150, 90, 10, 210, "angle='1.5707964'", "doorOrWindow") +
                        piece("Wardrobe", 60, 250, 100, 60, 200)));
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

void expect_no_raw_escape(const Outcome& r) {
  for (const char raw : {'\x1b', '\x07'})
    EXPECT_EQ((r.out + r.err).find(raw), std::string::npos) << r.err.substr(0, 500);
}

TEST(HostileAccepted, APieceHigherThanAFloorPlanHoldsIsLeftOutAndListed) {
  const std::string dir = temp_dir("hostile-high");
  write_file(dir + "/Home.xml",
             home(room("Den", rect(0, 0, 300, 300)) + piece("Kite", 150, 150, 50, 50, 50, "elevation='20000'")));
  const Outcome r = run({"import", dir + "/Home.xml", "-o", dir + "/plan.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(
      r.err.find(
          "pieceOfFurniture 'Kite' (line 4): reaches 200.5 m up, higher than a floor plan's obstacles may (100 m)"),
      std::string::npos)
      << r.err;
  EXPECT_TRUE(plan_from_text(read_file(dir + "/plan.json")).rooms.at(0).obstacles.empty());
  fs::remove_all(dir);
}

// A UTF-16 Home.xml, and one whose <home> follows a long comment in a file without an
// extension: homes to every command, the same floor plan as the plain UTF-8 file.
TEST(HostileAccepted, EveryCommandTellsAHomeByItsContent) {
  const std::string dir = temp_dir("hostile-content");
  const std::string xml = two_rooms_home();
  write_file(dir + "/plain.xml", xml);
  write_file(dir + "/utf16.xml", utf16le(xml));
  std::string commented = xml;
  commented.insert(commented.find("<home"), "<!-- " + std::string(8192, '-').replace(0, 1, "x") + " -->\n");
  write_file(dir + "/commented", commented);
  ASSERT_EQ(run({"import", dir + "/plain.xml", "-o", dir + "/plain.json"}).exit_code, 0);
  auto without_source = [](std::string json) {
    auto j = nlohmann::json::parse(json);
    j.erase("name");
    return j.dump();
  };
  for (const std::string name : {"utf16.xml", "commented"}) {
    SCOPED_TRACE(name);
    Outcome r = run({"import", dir + "/" + name, "-o", dir + "/" + name + ".json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(without_source(read_file(dir + "/" + name + ".json")), without_source(read_file(dir + "/plain.json")));
    r = run({"plan", dir + "/" + name, "-o", dir + "/" + name + "-plan", "--threads", "1"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    r = run({"coverage", dir + "/" + name, "--beacons", dir + "/" + name + "-plan/beacons.json", "--json"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    // Exported as UTF-8, its declaration saying so, and read back with the plan's beacons.
    r = run(
        {"export", dir + "/" + name + "-plan/plan.json", "--into", dir + "/" + name, "-o", dir + "/" + name + ".sh3d"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    r = run({"coverage", dir + "/" + name + ".sh3d", "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["beacons"],
              geometry::parse_plan(read_file(dir + "/" + name + "-plan/plan.json"), "plan.json").value->beacons.size());
  }
  fs::remove_all(dir);
}

TEST(HostileAccepted, NamesAreShownEscapedAndCutAndWhatIsLeftOutIsCounted) {
  const std::string dir = temp_dir("hostile-names");
  std::string rugs;
  for (int k = 0; k < 100; ++k) rugs += piece("Rug " + std::to_string(k), 50 + 2 * k, 150, 40, 40, 1, "level='l0'");
  // A piece's id only reaches messages: an escape in it is shown, not refused.
  rugs = piece("Ghost", 100, 100, 40, 40, 90, "level='l0' id='\x1b[2Jghost' visible='false'") + rugs;
  write_file(dir + "/Home.xml", home("  <level id='l0' name='\x1b]0;pwned\x07' elevation='0' height='250'/>\n"
                                     "  <level id='l1' name='" +
                                     std::string(1 << 20, 'L') + "' elevation='300' height='250'/>\n" +
                                     room("Den", rect(0, 0, 300, 300), "level='l0'") + rugs));
  Outcome r = run({"import", dir + "/Home.xml", "-o", dir + "/plan.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err.substr(0, 500);
  expect_no_raw_escape(r);
  EXPECT_NE(r.err.find("imported level '\\x1b]0;pwned\\x07' (of 2)"), std::string::npos) << r.err.substr(0, 500);
  EXPECT_NE(r.err.find("left out (101):"), std::string::npos) << r.err.substr(0, 500);
  EXPECT_NE(r.err.find("  pieceOfFurniture '\\x1b[2Jghost' (line 6): invisible\n"), std::string::npos)
      << r.err.substr(0, 500);
  EXPECT_NE(r.err.find("  ... and 71 more\n"), std::string::npos) << r.err.substr(0, 3000);
  EXPECT_LT(r.err.size(), 6000u);
  // The long level, chosen: its name is cut in the summary and in the floor plan's name.
  r = run({"import", dir + "/Home.xml", "--level", "l1", "-o", dir + "/upper.json"});
  EXPECT_EQ(r.exit_code, 2);  // no rooms there: the message names the level, cut
  EXPECT_LT(r.err.size(), 1000u) << r.err.substr(0, 500);
  EXPECT_NE(r.err.find("(1048576 bytes)"), std::string::npos) << r.err.substr(0, 500);
  fs::remove_all(dir);
}

// The entries of one zip with their sizes, CRCs and compressed sizes, read by libzip.
struct Stat {
  std::string name;
  std::uint64_t size = 0, comp_size = 0;
  std::uint32_t crc = 0;
};
std::vector<Stat> stats_of(const std::string& path) {
  int code = 0;
  zip_t* za = zip_open(path.c_str(), ZIP_RDONLY, &code);
  if (!za) throw std::runtime_error("not a zip: " + path);
  std::vector<Stat> out;
  for (zip_int64_t i = 0; i < zip_get_num_entries(za, 0); ++i) {
    zip_stat_t st;
    zip_stat_index(za, static_cast<zip_uint64_t>(i), 0, &st);
    out.push_back({st.name, st.size, st.comp_size, st.crc});
  }
  zip_discard(za);
  return out;
}

// A gigabyte model nothing reads: never decompressed, on import or export, and copied as it is.
TEST(HostileAccepted, AnUnusedGigabyteIsNeverLoaded) {
  const std::string dir = temp_dir("hostile-model");
  write_file(dir + "/big.sh3d",
             craft::zip({craft::deflated("Home.xml", two_rooms_home()),
                         craft::deflated_fill("models/huge.obj", std::uint64_t{1} << 30, '\0'),
                         craft::stored("../outside.txt", "escape"), craft::stored("/absolute.txt", "abs")}));
  Outcome r = run({"import", dir + "/big.sh3d", "-o", dir + "/floorplan.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_LT(r.peak_mib, 300.0);
  r = run({"plan", dir + "/big.sh3d", "-o", dir + "/plan", "--threads", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run({"export", dir + "/plan/plan.json", "--into", dir + "/big.sh3d", "-o", dir + "/out/planned.sh3d"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_LT(r.peak_mib, 300.0);
  const auto before = stats_of(dir + "/big.sh3d"), after = stats_of(dir + "/out/planned.sh3d");
  ASSERT_EQ(after.size(), before.size() + 1);  // and the beacon's model
  for (std::size_t i = 1; i < before.size(); ++i) {
    EXPECT_EQ(after[i].name, before[i].name);
    EXPECT_EQ(after[i].size, before[i].size);
    EXPECT_EQ(after[i].comp_size, before[i].comp_size);
    EXPECT_EQ(after[i].crc, before[i].crc);
  }
  // Entry names are names in the archive, never paths the export writes to.
  EXPECT_FALSE(fs::exists(dir + "/outside.txt"));
  EXPECT_FALSE(fs::exists(dir + "/out/../outside.txt"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir + "/out"), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

// A damaged model is the model's business until the export copies it: a stored one (whose
// CRC the copy checks) is then refused naming it, and nothing is written.
TEST(HostileAccepted, ADamagedStoredModelStopsOnlyTheExportNamingIt) {
  const std::string dir = temp_dir("hostile-damaged");
  auto model = craft::stored("models/chair.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  model.crc ^= 1u;
  write_file(dir + "/home.sh3d", craft::zip({craft::deflated("Home.xml", two_rooms_home()), model}));
  Outcome r = run({"plan", dir + "/home.sh3d", "-o", dir + "/plan", "--threads", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run({"export", dir + "/plan/plan.json", "--into", dir + "/home.sh3d", "-o", dir + "/out.sh3d"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir + "/home.sh3d: zip entry 'models/chair.obj': corrupt zip archive (CRC error)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir + "/out.sh3d"));
  fs::remove_all(dir);
}

// Home.xml of a zip, with one entry replaced.
std::string rezip_with(const std::string& sh3d, const std::string& xml) {
  auto entries = unzip(sh3d);
  for (auto& [name, data] : entries) {
    if (name == "Home.xml") data = xml;
  }
  return zip_of(entries);
}

TEST(HostileAccepted, AnEarlierExportsBeaconInsideAGroupIsReplaced) {
  const std::string dir = temp_dir("hostile-group");
  write_file(dir + "/home.sh3d", zip_of({{"Home.xml", two_rooms_home()}}));
  ASSERT_EQ(run({"plan", dir + "/home.sh3d", "-o", dir + "/plan", "--threads", "1"}).exit_code, 0);
  const std::size_t beacons =
      geometry::parse_plan(read_file(dir + "/plan/plan.json"), "plan.json").value->beacons.size();
  ASSERT_GT(beacons, 0u);
  Outcome r = run({"export", dir + "/plan/plan.json", "--into", dir + "/home.sh3d", "-o", dir + "/planned.sh3d"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The user groups the first beacon with a shelf in Sweet Home 3D.
  std::string xml;
  for (const auto& [name, data] : unzip(read_file(dir + "/planned.sh3d"))) {
    if (name == "Home.xml") xml = data;
  }
  const std::size_t start = xml.find("<pieceOfFurniture id=\"sappo-beacon-");
  ASSERT_NE(start, std::string::npos) << xml;
  const std::size_t end = xml.find("</pieceOfFurniture>", start) + std::string("</pieceOfFurniture>").size();
  xml.insert(end, "<pieceOfFurniture name='Shelf' x='60' y='60' width='40' depth='30' height='180'/></furnitureGroup>");
  xml.insert(start, "<furnitureGroup id='grp' name='Corner' x='40' y='40' width='80' depth='80' height='180'>");
  write_file(dir + "/grouped.sh3d", rezip_with(read_file(dir + "/planned.sh3d"), xml));
  r = run({"export", dir + "/plan/plan.json", "--into", dir + "/grouped.sh3d", "-o", dir + "/again.sh3d"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string again;
  for (const auto& [name, data] : unzip(read_file(dir + "/again.sh3d"))) {
    if (name == "Home.xml") again = data;
  }
  EXPECT_EQ(count_of(again, " sappo beacon\""), beacons) << again;
  EXPECT_EQ(count_of(again, "name=\"Shelf\""), 1u);
  r = run({"coverage", dir + "/again.sh3d", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["beacons"], beacons);
  fs::remove_all(dir);
}

TEST(HostileAccepted, ExportRefusesAPlanMadeForAnotherHome) {
  const std::string dir = temp_dir("hostile-other-home");
  write_file(dir + "/a.xml", two_rooms_home());
  write_file(dir + "/b.xml", home(room("Kitchen", rect(0, 0, 400, 300))));
  write_file(dir + "/c.xml", home(two_rooms() + room("Annex", rect(0, 310, 300, 600))));
  ASSERT_EQ(run({"plan", dir + "/a.xml", "-o", dir + "/plan", "--threads", "1"}).exit_code, 0);
  for (const auto& [into, rule] : std::vector<std::pair<std::string, std::string>>{
           {"b.xml",
            "home: the plan's room 'left' is not one of its rooms (kitchen): the plan was made for another home"},
           {"c.xml", "home: its room 'annex' is not in the plan: the plan was made for another home"}}) {
    const Outcome r = run({"export", dir + "/plan/plan.json", "--into", dir + "/" + into, "-o", dir + "/out.sh3d"});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(dir + "/" + into + ": " + rule), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir + "/out.sh3d"));
  }
  fs::remove_all(dir);
}

// Entities are never expanded: a billion laughs is a short room name, an external entity reads nothing.
TEST(HostileAccepted, EntitiesAreNeverExpanded) {
  const std::string dir = temp_dir("hostile-entities");
  std::string doctype = "<!DOCTYPE home [\n <!ENTITY lol \"lol\">\n";
  for (int k = 1; k <= 9; ++k) {
    doctype +=
        " <!ENTITY lol" + std::to_string(k) + " \"" + std::string("&lol") + (k > 1 ? std::to_string(k - 1) : "") + ";";
    for (int i = 0; i < 9; ++i) doctype += std::string("&lol") + (k > 1 ? std::to_string(k - 1) : "") + ";";
    doctype += "\">\n";
  }
  doctype += " <!ENTITY xxe SYSTEM \"file:///etc/passwd\">\n]>\n";
  std::string xml = home(room("&lol9;", rect(0, 0, 300, 300)) + room("&xxe;", rect(310, 0, 610, 300)));
  xml.insert(xml.find("<home"), doctype);
  write_file(dir + "/Home.xml", xml);
  const Outcome r = run({"import", dir + "/Home.xml", "-o", dir + "/plan.json"});
  EXPECT_LT(r.peak_mib, 200.0);
  if (r.exit_code == 0) {
    const std::string json = read_file(dir + "/plan.json");
    EXPECT_EQ(json.find("lollol"), std::string::npos);
    EXPECT_EQ(json.find("root:"), std::string::npos);
  } else {
    EXPECT_EQ(r.exit_code, 2) << r.err;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sappo::test
