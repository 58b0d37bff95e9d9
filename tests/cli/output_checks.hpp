// What the output tests look at: every file under a folder, byte for byte, before and after a
// run; and the tool run under a file-size limit (RLIMIT_FSIZE), which makes a write fail with
// EFBIG the way a full disk fails it with ENOSPC, for root too.
#pragma once

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "support.hpp"

namespace sappo::test {

// relative path → content ("<dir>" for a folder, "-> target" for a symbolic link).
using Tree = std::map<std::string, std::string>;

inline Tree snapshot(const std::string& root) {
  namespace fs = std::filesystem;
  Tree tree;
  if (!fs::exists(root)) return tree;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const std::string rel = e.path().lexically_relative(root).string();  // links not followed
    if (e.is_symlink()) {
      tree[rel] = "-> " + fs::read_symlink(e.path()).string();
    } else if (e.is_directory()) {
      tree[rel] = "<dir>";
    } else {
      tree[rel] = read_file(e.path().string());
    }
  }
  return tree;
}

// The names in a tree, for a readable failure.
inline std::string names(const Tree& tree) {
  std::string s;
  for (const auto& [name, content] : tree) s += name + "\n";
  return s;
}

// Runs the built `sappo` with every file it writes limited to `max_file_bytes`, from `cwd`
// when given, and as user `uid` when given and the tests run as root (root ignores file
// permissions). SIGXFSZ keeps its default action (death) in the child: the tool must ignore it
// itself to report the failure.
// `binary`: the tool to run (another user may not reach the build tree: a checkout under /root).
inline RunResult run_sappo_limited(const std::vector<std::string>& args, rlim_t max_file_bytes,
                                   const std::string& cwd = "", uid_t uid = 0,
                                   const std::string& binary = SAPPO_BINARY) {
  const std::string dir = temp_dir("run-limited");
  const std::string out_path = dir + "/out", err_path = dir + "/err";
  std::vector<std::string> all{binary};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int out = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0 || err < 0 || ::dup2(out, 1) < 0 || ::dup2(err, 2) < 0) ::_exit(126);
    if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) ::_exit(126);
    if (uid != 0 && ::getuid() == 0 && (::setgid(uid) != 0 || ::setuid(uid) != 0)) ::_exit(126);
    std::signal(SIGXFSZ, SIG_DFL);
    const rlimit limit{max_file_bytes, max_file_bytes};
    if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(126);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(out_path);
  r.err = read_file(err_path);
  if (WIFSIGNALED(status)) r.err += "\n(killed by signal " + std::to_string(WTERMSIG(status)) + ")";
  std::filesystem::remove_all(dir);
  return r;
}

// A copy of examples/<name> in `dir`, under `as`.
inline std::string copy_example(const std::string& name, const std::string& dir, const std::string& as) {
  const std::string path = dir + "/" + as;
  write_file(path, read_file(example_path(name)));
  return path;
}

// The seed room and its beacons, copied into a fresh folder removed at the end.
struct Inputs {
  std::string dir = temp_dir("outputs");
  std::string floorplan = copy_example("seed_room.json", dir, "room.json");
  std::string beacons = copy_example("seed_room.beacons.json", dir, "room.beacons.json");
  ~Inputs() { std::filesystem::remove_all(dir); }
};

// A refused run: exit 2, `message` on stderr, nothing on stdout, the folder as before.
inline void expect_nothing_written(const RunResult& r, const std::string& message, const std::string& dir,
                                   const Tree& before) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("(Success)"), std::string::npos) << r.err;
  const Tree after = snapshot(dir);
  EXPECT_TRUE(after == before) << "now:\n" << names(after) << "before:\n" << names(before);
}

}  // namespace sappo::test
