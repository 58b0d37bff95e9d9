// What the firmware target tests share: the cross compilers CMake found, and a shell.
#pragma once

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "support.hpp"

namespace sappo::test {
namespace {

namespace fs = std::filesystem;

struct Tool {
  const char* path;
  const char* package;
};

// A missing cross compiler fails the test: setup.sh installs them for this suite.
// Whether the tool is there, as an assertion result: a test says ASSERT_TRUE(found(tool)) so
// that it stops at a missing cross-compiler (an ASSERT inside a helper would stop the helper only).
[[nodiscard]] inline ::testing::AssertionResult found(const Tool& tool) {
  if (tool.path[0] != '\0' && fs::exists(tool.path)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "not found: install " << tool.package << " (sh setup.sh test does)";
}

const Tool kAvrGcc{SAPPO_AVR_GCC, "gcc-avr avr-libc"};
const Tool kAvrGxx{SAPPO_AVR_GXX, "gcc-avr avr-libc"};
const Tool kAvrSize{SAPPO_AVR_SIZE, "binutils-avr"};
const Tool kArmGcc{SAPPO_ARM_GCC, "gcc-arm-none-eabi libnewlib-arm-none-eabi"};
const Tool kArmGxx{SAPPO_ARM_GXX, "gcc-arm-none-eabi libnewlib-arm-none-eabi"};
const Tool kArmNm{SAPPO_ARM_NM, "binutils-arm-none-eabi"};

struct Shell {
  int exit_code;
  std::string output;  // stdout and stderr
};

Shell shell(const std::string& command, const std::string& scratch) {
  const std::string log = scratch + "/command.log";
  const int status = std::system((command + " >'" + log + "' 2>&1").c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_file(log)};
}

std::string q(const std::string& s) { return "'" + s + "'"; }

}  // namespace
}  // namespace sappo::test
