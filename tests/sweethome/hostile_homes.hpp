// Home files a hostile or careless sender could make (issue 30), written by the tests: each
// one asks more than a home may (a limit), or lies (sizes, CRCs), or hides escapes in its
// names. And the `sappo` runs that open them, measured: exit code, output, peak memory.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "homes.hpp"
#include "support.hpp"
#include "zip_craft.hpp"

namespace sappo::test::hostile {

using namespace sh3d;

struct Outcome {
  int exit_code = -1;  // -1: killed (the watchdog, or a signal: see signal)
  int signal = 0;
  bool timed_out = false;
  double peak_mib = 0;  // the child's peak resident memory
  double seconds = 0;
  std::string out, err;
};

// `sappo args...` under a 4 GiB address-space cap (so that runaway memory fails rather than
// swaps), killed after `watchdog_s`: a hang is a failure, not a stuck suite.
inline Outcome run(const std::vector<std::string>& args, double watchdog_s = 120) {
  const std::string dir = temp_dir("hostile-run");
  const std::string out = dir + "/out", err = dir + "/err";
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    rlimit cap{std::uint64_t{4} << 30, std::uint64_t{4} << 30};
    ::setrlimit(RLIMIT_AS, &cap);
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(o, 1);
    ::dup2(e, 2);
    std::vector<char*> argv{const_cast<char*>(SAPPO_BINARY)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(SAPPO_BINARY, argv.data());
    ::_exit(127);
  }
  Outcome r;
  int status = 0;
  rusage usage{};
  while (true) {
    const pid_t done = ::wait4(pid, &status, WNOHANG, &usage);
    if (done == pid) break;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (r.seconds > watchdog_s) {
      ::kill(pid, SIGKILL);
      ::wait4(pid, &status, 0, &usage);
      r.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.peak_mib = static_cast<double>(usage.ru_maxrss) / 1024.0;  // kilobytes on Linux
  r.out = read_file(out);
  r.err = read_file(err);
  std::filesystem::remove_all(dir);
  return r;
}

// Furniture groups nested `depth` deep around one chair, in a room.
inline std::string deep_groups(int depth) {
  std::string body = room("Den", rect(0, 0, 300, 300));
  for (int i = 0; i < depth; ++i) body += "<furnitureGroup name='g' x='150' y='150' width='50' depth='50' height='90'>";
  body += "<pieceOfFurniture name='Chair' x='150' y='150' width='50' depth='50' height='90'/>";
  for (int i = 0; i < depth; ++i) body += "</furnitureGroup>";
  return home(body + "\n");
}

// Star-shaped rooms of 100-200 points piled on each other in a few metres.
inline std::string piled_stars(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> centre(0, 2000), spike(50, 400), notch(20, 100);
  std::uniform_int_distribution<int> npoints(100, 200);
  std::string body;
  for (int k = 0; k < count; ++k) {
    const double cx = centre(rng), cy = centre(rng);
    const int n = npoints(rng);
    std::vector<std::pair<double, double>> pts;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * 3.14159265358979 * i / n, r = i % 2 ? spike(rng) : notch(rng);
      pts.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
    }
    body += room("Star " + std::to_string(k), points(pts));
  }
  return home(body);
}

// `count` rooms of 60 × 60 cm in rows of 100.
inline std::string many_rooms(int count) {
  std::string body;
  body.reserve(static_cast<std::size_t>(count) * 120);
  for (int k = 0; k < count; ++k) {
    const double x = (k % 100) * 70.0, y = (k / 100) * 70.0;
    body += room("R" + std::to_string(k), rect(x, y, x + 60, y + 60));
  }
  return home(body);
}

// `count` chairs in one 30 × 30 m room.
inline std::string crowded_room(int count) {
  std::string body = room("Hall", rect(0, 0, 3000, 3000));
  for (int k = 0; k < count; ++k) {
    body += piece("Chair " + std::to_string(k), 20 + (k % 80) * 37.0, 20 + (k / 80) * 37.0, 20, 20, 90);
  }
  return home(body);
}

// UTF-16LE with a byte-order mark: what some tools write.
inline std::string utf16le(const std::string& ascii) {
  std::string out = "\xFF\xFE";
  for (char c : ascii) {
    out += c;
    out += '\0';
  }
  return out;
}

}  // namespace sappo::test::hostile
