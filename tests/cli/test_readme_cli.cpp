// The README's commands, run as it shows them, print the lines it shows (timings aside): the
// worked example cannot drift from the tool. Commands whose inputs are not in the repository
// (a Sweet Home 3D home saved by the user) or that take minutes (ten-minute simulated walks)
// are listed as such and checked by their own tests.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>

#include "support.hpp"

namespace sappo::test {
namespace {

struct Shown {
  std::string command;             // after "./build/sappo "
  std::vector<std::string> lines;  // what the README shows it printing
};

// Every "$ ./build/sappo …" in the README's code blocks, with its continuation lines and the
// lines shown under it up to the next command or the block's end.
std::vector<Shown> shown_commands(const std::string& readme) {
  std::vector<Shown> out;
  std::istringstream in(readme);
  std::string line;
  bool block = false;
  Shown* current = nullptr;
  bool continued = false;
  while (std::getline(in, line)) {
    if (line.rfind("```", 0) == 0) {
      block = !block;
      current = nullptr;
      continue;
    }
    if (!block) continue;
    if (continued && current) {
      continued = !line.empty() && line.back() == '\\';
      current->command += " " + std::regex_replace(line, std::regex("^\\s+|\\s*\\\\$"), "");
      continue;
    }
    if (line.rfind("$ ./build/sappo ", 0) == 0) {
      out.push_back({line.substr(16), {}});
      current = &out.back();
      continued = !line.empty() && line.back() == '\\';
      if (continued) current->command = std::regex_replace(current->command, std::regex("\\s*\\\\$"), "");
      continue;
    }
    if (line.rfind("$ ", 0) == 0) {
      current = nullptr;
      continue;
    }
    if (current && line.find("...") == std::string::npos && !line.empty()) current->lines.push_back(line);
  }
  return out;
}

// Spaces collapsed, wall-clock times masked: "in 6.0 s", a per-room row's seconds column.
std::string normalised(std::string line) {
  line = std::regex_replace(line, std::regex("\\s+"), " ");
  line = std::regex_replace(line, std::regex(" in [0-9]+\\.[0-9]+ s"), " in T s");
  line = std::regex_replace(line, std::regex("^(\\S+ [0-9]+ [0-9.]+% [0-9]+) [0-9]+\\.[0-9]+"), "$1 T");
  return line;
}

std::vector<std::string> words(const std::string& command) {
  std::vector<std::string> out;
  std::istringstream in(command);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// What this test runs, by the command's start; the rest are named with why not.
const char* const kRun[] = {"plan examples/seed_room.json", "coverage examples/seed_room.json", "plan -o out/rooms",
                            "plan --house -o out/house"};
const char* const kNotRun[] = {"simulate ",        "verify ", "import Studio.sh3d",
                               "plan Studio.sh3d", "export ", "coverage Studio-planned.sh3d"};

TEST(Readme, ItsCommandsPrintWhatItShows) {
  const auto commands = shown_commands(read_file(std::string(SAPPO_SOURCE_DIR) + "/README.md"));
  ASSERT_GE(commands.size(), 8u);
  int ran = 0;
  const std::string dir = temp_dir("readme");
  for (const auto& shown : commands) {
    const bool run =
        std::any_of(std::begin(kRun), std::end(kRun), [&](const char* p) { return shown.command.rfind(p, 0) == 0; });
    const bool skipped = std::any_of(std::begin(kNotRun), std::end(kNotRun),
                                     [&](const char* p) { return shown.command.rfind(p, 0) == 0; });
    EXPECT_TRUE(run || skipped) << "a README command this test neither runs nor names: " << shown.command;
    if (!run) continue;
    std::vector<std::string> args;
    for (std::string w : words(shown.command)) {
      if (w.rfind("examples/", 0) == 0) w = std::string(SAPPO_EXAMPLES) + w.substr(8);
      if (w.rfind("out/", 0) == 0) w = dir + w.substr(3);
      args.push_back(w);
    }
    args.push_back("--threads");
    args.push_back("2");
    if (shown.command.rfind("coverage", 0) == 0) args.resize(args.size() - 2);
    const RunResult r = run_sappo(args);
    ASSERT_EQ(r.exit_code, 0) << shown.command << "\n" << r.err;
    std::vector<std::string> printed;
    std::istringstream all(r.out + "\n" + r.err);
    for (std::string l; std::getline(all, l);) {
      for (auto at = l.find(dir); at != std::string::npos; at = l.find(dir)) l.replace(at, dir.size(), "out");
      printed.push_back(normalised(l));
    }
    for (const auto& line : shown.lines) {
      EXPECT_NE(std::find(printed.begin(), printed.end(), normalised(line)), printed.end())
          << "README shows `" << line << "` under `" << shown.command << "`; the tool printed:\n"
          << r.out << r.err;
    }
    ++ran;
  }
  EXPECT_EQ(ran, 4);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sappo::test
