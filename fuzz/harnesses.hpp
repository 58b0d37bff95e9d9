// The fuzz harnesses (issue 22): each takes one input as bytes, runs it through a reader a
// user's file goes through (and, for `coverage`, a whole evaluation of a small house), and says
// what is wrong with the outcome, or nothing. The same functions serve libFuzzer's entry point
// (entry.cpp, built with clang and the sanitizers) and the replay of the kept inputs in the
// ordinary test suite (tests/fuzz), so every crash once found stays a test without clang.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace sappo::fuzz {

// "" when the outcome is legal: a value that survives its own checks, or one Diagnostic naming
// the file, a place and a rule. Anything else is a description of the fault. An exception
// escaping is a fault too: the harnesses let it through, so that libFuzzer stops on it and
// the replay test reports it.
std::string check_floorplan(std::string_view bytes);
std::string check_beacons(std::string_view bytes);
std::string check_plan(std::string_view bytes);
std::string check_log(std::string_view bytes);
std::string check_path(std::string_view bytes);
std::string check_coverage(std::string_view bytes);
// A Sweet Home 3D home (a .sh3d zip or a bare Home.xml): imported, its floor plan and beacons
// through their readers, then, with a room or more, exported with its own plan and read again.
std::string check_home(std::string_view bytes);

using Harness = std::string (*)(std::string_view);
// By name ("floorplan", "beacons", "plan", "log", "path", "coverage", "home"); null when unknown.
Harness harness(std::string_view name);

}  // namespace sappo::fuzz
