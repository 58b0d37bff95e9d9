// Homes from anywhere (issue 30): every command that opens a home (import, coverage, plan,
// export) either takes it or refuses it with exit 2 and one message naming the file, the
// element and its line and the rule; always in bounded memory and time, with nothing written
// and no raw terminal escape printed. The homes are made here (hostile_homes.hpp), crafted
// byte by byte where libzip would not write them.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <iostream>

#include "hostile_homes.hpp"
#include "sappo/geometry/io.hpp"
#include "sappo/geometry/plan_file.hpp"
#include "sappo/sweethome/home.hpp"

namespace sappo::test {
namespace {

using namespace hostile;
namespace fs = std::filesystem;

// A home refused, and how: the element and the rule its message must name ("|" between
// alternatives is not used here: each rule is one fragment of the message).
struct Refused {
  std::string name;
  std::string file;                    // its file name
  std::function<std::string()> bytes;  // made when the test runs
  std::string place;                   // e.g. "room 'Den' (line 3)"
  std::string rule;
};
void PrintTo(const Refused& r, std::ostream* os) { *os << r.name; }

std::string small_home_xml() { return home(room("Den", rect(0, 0, 300, 300))); }

// A plan of another, valid home, made once: export reads the home it is given before comparing.
const std::string& other_plan() {
  static const std::string path = [] {
    const std::string dir = temp_dir("hostile-other");
    write_file(dir + "/other.xml", small_home_xml());
    const Outcome r = run({"plan", dir + "/other.xml", "-o", dir + "/plan", "--threads", "1"});
    if (r.exit_code != 0) throw std::runtime_error("the other home's plan: " + r.err);
    return dir + "/plan/plan.json";
  }();
  return path;
}

std::vector<Refused> refused_homes() {
  using craft::deflated;
  using craft::deflated_fill;
  using craft::zip;
  return {
      {"GroupsNested20000Deep", "deep.sh3d",
       [] {
         return zip_of({{"Home.xml", deep_groups(20000)}});
       },
       "furnitureGroup 'g' (line 4)", "furniture groups nested deeper than the limit of 100"},
      {"ArcAHairShortOfAFullTurn", "arc.sh3d",
       [] {
         return zip_of({{"Home.xml", home(room("Den", rect(0, 0, 300, 300)) +
                                          wall("w1", 50, 50, 250, 50, 10, "arcExtent='6.2831850'"))}});
       },
       "wall 'w1' (line 4)", "km and leaves the ±10 km a floor plan may span"},
      {"WallOf200km", "long.sh3d",
       [] {
         return zip_of(
             {{"Home.xml", home(room("Den", rect(0, 0, 300, 300)) + wall("w1", 0, 0, 2e7, 0, 10, "arcExtent='1'"))}});
       },
       "wall 'w1' (line 4)", "xEnd='20000000.000000' is outside ±1e+06 cm (10 km, the limit for coordinates)"},
      {"ZipClaims3GBForHomeXml", "claims.sh3d",
       [] {
         auto e = deflated("Home.xml", small_home_xml());
         e.size = 3000000000u;
         return zip({e});
       },
       "zip entry 'Home.xml'", "more than the limit of 64 MiB for a Home.xml"},
      {"ZipClaimsFFFFFFF0ForHomeXml", "claims.sh3d",
       [] {
         auto e = deflated("Home.xml", small_home_xml());
         e.size = 0xFFFFFFF0u;
         return zip({e});
       },
       "zip entry 'Home.xml'", "more than the limit of 64 MiB for a Home.xml"},
      {"HomeXmlOf1GiBOfSpaces", "spaces.sh3d",
       [] { return zip({deflated_fill("Home.xml", std::uint64_t{1} << 30, ' ')}); }, "zip entry 'Home.xml'",
       "declares 1024 MiB, more than the limit of 64 MiB for a Home.xml"},
      {"HomeXmlHoldsMoreThanItDeclares", "bomb.sh3d",
       [] {
         auto e = deflated_fill("Home.xml", std::uint64_t{200} << 20, ' ');
         e.size = 100;
         return zip({e});
       },
       "zip entry 'Home.xml'", "it holds more than the 100 bytes it declares"},
      {"HomeXmlCrcMismatch", "crc.sh3d",
       [] {
         auto e = deflated("Home.xml", small_home_xml());
         e.crc ^= 0x5a5a5a5au;
         return zip({e});
       },
       "zip entry 'Home.xml'", "CRC error"},
      {"InvalidUtf8InARoomName", "Home.xml",
       [] {
         return home(
             room("Bad\xff"
                  "name",
                  rect(0, 0, 300, 300)));
       },
       "room 'Bad\\xffname' (line 3)", "name: must be valid UTF-8 text: byte 3 is \\xff"},
      {"InvalidUtf8InAPieceName", "Home.xml",
       [] { return home(room("Den", rect(0, 0, 300, 300)) + piece("Sofa\xc3", 100, 100, 80, 80, 80)); },
       "pieceOfFurniture 'Sofa\\xc3' (line 4)", "must be valid UTF-8 text: byte 4 is \\xc3"},
      {"PointAt1e308", "Home.xml",
       [] {
         return home(room("Den", points({{0, 0}, {300, 0}, {300, 300}}) + "<point x='1e308' y='1'/>"));
       },
       "point (line 3)", "x='1e308' is outside ±1e+06 cm"},
      {"PointAt20km", "Home.xml", [] { return home(room("Den", rect(0, 0, 2000000, 300))); }, "point (line 3)",
       "x='2000000.000000' is outside ±1e+06 cm"},
      {"EscapesInARoomName", "Home.xml", [] { return home(room("\x1b]0;pwned\x07\x1b[2J", rect(0, 0, 300, 300))); },
       "room '\\x1b]0;pwned\\x07\\x1b[2J' (line 3)", "must not contain control characters"},
      {"MegabyteRoomName", "Home.xml", [] { return home(room(std::string(1 << 20, 'A'), rect(0, 0, 300, 300))); },
       "room 'AAAAAAAAAA", "… (1048576 bytes)' (line 3): name: a name of at most 200 bytes, got 1048576"},
      {"ObstaclesOverTheRoomLimit", "Home.xml", [] { return crowded_room(5934); },
       "pieceOfFurniture 'Chair 1000' (line 1004)", "more than the limit of 1000"},
      {"RoomsOverTheLimit", "Home.xml", [] { return many_rooms(6000); }, "room 'R5000' (line 5003)",
       "the home has 5001 rooms, more than the limit of 5000"},
      {"HundredThousandRooms", "Home.xml", [] { return many_rooms(100000); }, "room 'R5000' (line 5003)",
       "the home has 5001 rooms, more than the limit of 5000"},
      {"PiledStarRooms", "Home.xml", [] { return piled_stars(400, 30); }, "room 'Star ",
       "rooms drawn over each other: their outlines may cross up to"},
      {"BeaconPropertyNotANumber", "Home.xml",
       [] {
         return home(
             room("Den", rect(0, 0, 300, 300)) +
             "  <pieceOfFurniture name='B1 sappo beacon' x='2' y='150' width='8' depth='4' height='6' elevation='167'>"
             "<property name='sappo.arc_deg' value='1.5abc'/></pieceOfFurniture>\n");
       },
       "pieceOfFurniture 'B1 sappo beacon' (line 4)", "the property sappo.arc_deg='1.5abc' is not a number"},
      {"BeaconTransducerNotUtf8", "Home.xml",
       [] {
         return home(
             room("Den", rect(0, 0, 300, 300)) +
             "  <pieceOfFurniture name='B1 sappo beacon' x='2' y='150' width='8' depth='4' height='6' elevation='167'>"
             "<property name='sappo.transducer' value='hc\xfe'/></pieceOfFurniture>\n");
       },
       "pieceOfFurniture 'B1 sappo beacon' (line 4)",
       "the property sappo.transducer must be valid UTF-8 text: byte 2 is \\xfe"},
  };
}

class RefusedHome : public ::testing::TestWithParam<Refused> {};

// Every command that reads a home refuses it the same way.
TEST_P(RefusedHome, EveryCommandExitsTwoNamingTheElementInBoundedMemoryWritingNothing) {
  const Refused& c = GetParam();
  const std::string dir = temp_dir("hostile");
  const std::string path = dir + "/" + c.file;
  write_file(path, c.bytes());
  const std::vector<std::vector<std::string>> commands = {
      {"import", path, "-o", dir + "/out/floorplan.json"},
      {"coverage", path, "--json"},
      {"plan", path, "-o", dir + "/out/plan"},
      {"export", other_plan(), "--into", path, "-o", dir + "/out/planned.sh3d"},
  };
  for (const auto& args : commands) {
    const Outcome r = run(args);
    SCOPED_TRACE(args[0]);
    EXPECT_FALSE(r.timed_out);
    EXPECT_EQ(r.exit_code, 2) << "signal " << r.signal << ": " << r.err.substr(0, 2000);
    EXPECT_LT(r.peak_mib, 1024.0);
    EXPECT_NE(r.err.find(path + ": " + c.place), std::string::npos) << r.err.substr(0, 2000);
    EXPECT_NE(r.err.find(c.rule), std::string::npos) << r.err.substr(0, 2000);
    EXPECT_EQ(r.err.find("please report"), std::string::npos) << r.err.substr(0, 2000);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err.substr(0, 2000);
    EXPECT_LT(r.err.size(), 2000u);
    for (const char raw : {'\x1b', '\x07'}) EXPECT_EQ((r.out + r.err).find(raw), std::string::npos);
    EXPECT_FALSE(fs::exists(dir + "/out")) << "something was written";
    std::cout << "  " << c.name << ", " << args[0] << ": " << r.seconds << " s, " << r.peak_mib << " MiB peak\n";
  }
  fs::remove_all(dir);
}

std::string refused_name(const ::testing::TestParamInfo<Refused>& p) { return p.param.name; }
INSTANTIATE_TEST_SUITE_P(Hostile, RefusedHome, ::testing::ValuesIn(refused_homes()), refused_name);

// What the file is, said: a FIFO, a device, a directory, a missing file.
TEST(HostileFiles, WhatCannotBeReadSaysWhy) {
  const std::string dir = temp_dir("hostile-files");
  ASSERT_EQ(::mkfifo((dir + "/fifo.sh3d").c_str(), 0644), 0);
  fs::create_directory(dir + "/folder.sh3d");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {dir + "/fifo.sh3d", "(file): not a regular file (a FIFO)"},
      {"/dev/zero", "(file): not a regular file (a character device)"},
      {dir + "/folder.sh3d", "(file): not a regular file (a directory)"},
      {dir + "/missing.sh3d", "(file): cannot be read (No such file or directory)"},
  };
  for (const auto& [path, rule] : cases) {
    const Outcome r = run({"import", path, "-o", dir + "/out.json"}, 30);
    EXPECT_EQ(r.exit_code, 2) << path << ": " << r.err;
    EXPECT_NE(r.err.find(path + ": " + rule), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir + "/out.json"));
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sappo::test
