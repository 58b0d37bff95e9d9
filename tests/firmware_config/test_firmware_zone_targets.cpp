// The robot's side of a house of radio zones (docs/firmware.md §4.1) on its own compilers.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <regex>

#include "plans.hpp"
#include "sappo/geometry/plan_file.hpp"
#include "support.hpp"
#include "targets_support.hpp"

namespace sappo::test {
namespace {

// A house of radio zones (the 20 × 10 grid of issue 22, 600 beacons): the robot's zone
// machinery builds for the Cortex-M4 without heap or doubles, and on the host it localizes
// along a walk across the whole grid, through the zone borders, with every fix right.
TEST(FirmwareTargetsZones, TheRobotLocalizesAcrossZoneBordersAndFitsACortexM4) {
  ASSERT_TRUE(found(kArmGcc));
  ASSERT_TRUE(found(kArmGxx));
  ASSERT_TRUE(found(kArmNm));
  const std::string dir = temp_dir("fw-zones");
  write_file(dir + "/plan.json", geometry::plan_to_json(grid_plan(20, 10)));
  const auto made = run_sappo({"firmware", dir + "/plan.json", "-o", dir + "/fw"});
  ASSERT_EQ(made.exit_code, 0) << made.err;
  EXPECT_NE(made.out.find("wrote 600 beacon headers in "), std::string::npos) << made.out;
  EXPECT_NE(made.out.find(" radio zones (channels "), std::string::npos) << made.out;
  // A beacon that reports to more than one zone builds for the ATmega328 as before, and the
  // report loop over its {channel, id} rows (flash) with it.
  ASSERT_TRUE(found(kAvrGcc));
  std::string guest;
  for (const auto& entry : fs::directory_iterator(dir + "/fw")) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("beacon_", 0) == 0 && read_file(entry.path().string()).find("/* zone ") != std::string::npos) {
      guest = name;
      break;
    }
  }
  ASSERT_FALSE(guest.empty()) << "no beacon is a guest of another zone";
  write_file(dir + "/config.h", "#include \"" + guest + "\"\n");
  write_file(
      dir + "/reports.c",
      "#include \"" + guest +
          "\"\nvolatile uint8_t radio;\nint main(void) {\n"
          "  for (uint8_t k = 0; k < SAPPO_BEACON_REPORTS; ++k) {\n"
          "    radio = pgm_read_byte(&sappo_reports[k][0]);\n    radio = pgm_read_byte(&sappo_reports[k][1]);\n  }\n"
          "  return SAPPO_BEACON_ZONE < SAPPO_ZONES ? 0 : 1;\n}\n");
  const std::string avr = std::string(kAvrGcc.path) +
                          " -mmcu=atmega328p -Os -Wall -Wextra -Werror -std=gnu11 -pedantic -I" + q(dir + "/fw") +
                          " -I" + q(dir) + " ";
  auto b =
      shell(avr + q(std::string(SAPPO_FIRMWARE_TARGETS) + "/beacon_main.c") + " -o " + q(dir + "/beacon.elf"), dir);
  ASSERT_EQ(b.exit_code, 0) << guest << ":\n" << b.output;
  b = shell(avr + q(dir + "/reports.c") + " -o " + q(dir + "/reports.elf"), dir);
  ASSERT_EQ(b.exit_code, 0) << guest << ":\n" << b.output;

  const std::string source = std::string(SAPPO_FIRMWARE_TARGETS) + "/robot_zones_main.cpp";
  const std::string target = " -mcpu=cortex-m4 -mthumb -mfloat-abi=hard";
  auto r = shell(std::string(kArmGxx.path) + target +
                     " -std=c++17 -fno-exceptions -fno-rtti -Os -nostdinc++"
                     " -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wdouble-promotion -Werror"
                     " -ffunction-sections -fdata-sections -I" +
                     q(dir + "/fw") + " -c " + q(source) + " -o " + q(dir + "/robot.o"),
                 dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = shell(std::string(kArmGcc.path) + target + " -Wl,--gc-sections --specs=nosys.specs " + q(dir + "/robot.o") +
                " -lm -o " + q(dir + "/robot.elf"),
            dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = shell(std::string(kArmNm.path) + " -S --size-sort -C " + q(dir + "/robot.elf"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  static const std::regex forbidden(R"((malloc|calloc|realloc|_Znwj|_Znaj|__aeabi_d(add|sub|mul|div)))");
  std::smatch m;
  EXPECT_FALSE(std::regex_search(r.output, m, forbidden)) << "found " << m.str();
  // The robot's RAM: one zone's Deployment and Localizer (the_zones), reported for the notes.
  static const std::regex zones_symbol(R"(([0-9a-f]+) ([0-9a-f]+) [bBdD] \(anonymous namespace\)::the_zones)");
  ASSERT_TRUE(std::regex_search(r.output, m, zones_symbol))
      << r.output.substr(r.output.size() > 3000 ? r.output.size() - 3000 : 0);
  const long zone_ram = std::stol(m[2].str(), nullptr, 16);
  std::cout << "Cortex-M4: sappo_deployment::Zones<float> takes " << zone_ram << " bytes of RAM\n";
  EXPECT_LT(zone_ram, 160 * 1024) << "one zone's core must fit a 192 KB Cortex-M4 beside the firmware";
  // The walk, on the host: along the first row of rooms (its doors at y 1.05..1.95), then up
  // the last column (its doors at x 58.05..58.95).
  const auto built = shell(std::string(SAPPO_HOST_CXX) +
                               " -std=c++17 -O2 -Wall -Wextra -Wpedantic -Wshadow -Werror -DSAPPO_RUN_WALK"
                               " -DWALK_X0=0.5 -DWALK_Y0=1.5 -DWALK_X1=58.5 -DWALK_Y1=29.5 -DWALK_MIN_SWITCHES=2 -I" +
                               q(dir + "/fw") + " " + q(source) + " -o " + q(dir + "/walk"),
                           dir);
  ASSERT_EQ(built.exit_code, 0) << built.output;
  const auto ran = shell(q(dir + "/walk"), dir);
  std::cout << ran.output;
  EXPECT_EQ(ran.exit_code, 0)
      << ran.output
      << "robot_zones_main exit codes: 1 load failed, 2 no usable fix, 3 a beacon heard the "
         "robot off its zone's channel, 4 a fix more than 5 mm off, 5 too few zone switches, 6 poor "
         "geometry in more than 5 % of the cycles";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sappo::test
