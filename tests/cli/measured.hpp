// Running the built sappo in a child of its own, measuring it (tests/cli).
#pragma once

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "support.hpp"

namespace sappo::test {

namespace fs = std::filesystem;

struct Measured {
  int exit_code = -1;
  long peak_kb = 0;  // the child's peak resident set (ru_maxrss)
  double seconds = 0.0;
  std::string err;
};

// Runs sappo in a child of its own, so that its peak memory is its own (wait4's rusage), with
// an optional file-size limit (RLIMIT_FSIZE, bytes; 0: none).
inline Measured run_measured(const std::vector<std::string>& args, rlim_t file_size_limit = 0) {
  const std::string dir = temp_dir("measured");
  const std::string err_path = dir + "/err";
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (file_size_limit > 0) {
      const rlimit limit{file_size_limit, file_size_limit};
      ::setrlimit(RLIMIT_FSIZE, &limit);
    }
    if (!std::freopen("/dev/null", "w", stdout) || !std::freopen(err_path.c_str(), "w", stderr)) ::_exit(126);
    std::vector<char*> argv;
    std::string exe = SAPPO_BINARY;
    argv.push_back(exe.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  Measured m;
  int status = 0;
  rusage usage{};
  if (pid > 0 && ::wait4(pid, &status, 0, &usage) == pid) {
    m.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    m.peak_kb = usage.ru_maxrss;
  }
  m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  m.err = read_file(err_path);
  fs::remove_all(dir);
  return m;
}

// Whatever the tool staged beside its outputs, left behind.
inline std::vector<std::string> leftovers(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().rfind(".sappo-staging-", 0) == 0) out.push_back(e.path().string());
  }
  return out;
}

}  // namespace sappo::test
