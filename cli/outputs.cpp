#include "outputs.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <map>
#include <set>
#include <system_error>

#include "common.hpp"

namespace sappo::cli {
namespace fs = std::filesystem;

namespace {

std::string reason(int err) { return std::strerror(err); }

// Absolute with `.` and `..` folded: the name a file is created under (a symbolic link at the
// end is replaced, not followed, as rename() does).
fs::path absolute_path(const std::string& path) {
  std::error_code ec;
  fs::path abs = fs::absolute(path, ec);
  if (ec) abs = path;
  abs = abs.lexically_normal();
  if (abs.filename().empty() && abs.has_parent_path() && abs != abs.root_path()) abs = abs.parent_path();
  return abs;
}

// The same with every symbolic link of its existing part resolved: two names of one file
// resolve alike.
std::string resolved_path(const std::string& path) {
  std::error_code ec;
  const fs::path abs = absolute_path(path);
  const fs::path r = fs::weakly_canonical(abs, ec);
  return ec ? abs.string() : r.string();
}

bool inside(const std::string& path, const std::string& dir) {
  return path.size() > dir.size() && path.compare(0, dir.size(), dir) == 0 &&
         (dir.back() == '/' || path[dir.size()] == '/');
}

// The deepest directory above `abs` that exists; `shown` and `what` make the message when a
// file stands where a directory must be.
fs::path existing_ancestor(const fs::path& abs, const std::string& shown, const std::string& what) {
  for (fs::path up = abs.parent_path();; up = up.parent_path()) {
    struct stat st {};
    if (::stat(up.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode)) throw UsageError(shown + ": " + what + ": " + up.string() + " is not a directory");
      return up;
    }
    // ENOTDIR: a file further up; the loop reaches it and says so.
    if (errno != ENOENT && errno != ENOTDIR) {
      throw UsageError(shown + ": " + what + " (" + up.string() + ": " + reason(errno) + ")");
    }
    if (up == up.parent_path()) throw UsageError(shown + ": " + what + ": no directory above it exists");
  }
}

void check_access(const fs::path& dir, const std::string& shown, const std::string& what) {
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    throw UsageError(shown + ": " + what + ": directory " + dir.string() + " is not writable (" + reason(errno) + ")");
  }
}

// Writes `bytes` to a new file `path`, checking every write, the fsync and the close: errno
// on failure, 0 on success.
int write_new_file(const fs::path& path, const std::string& bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) return errno;
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : EIO;
      ::close(fd);
      return err;
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    return err;
  }
  return ::close(fd) != 0 ? errno : 0;
}

// mkdir -p below `base`, which exists: errno on failure.
int make_dirs(const fs::path& base, const fs::path& rel) {
  fs::path at = base;
  for (const auto& part : rel) {
    at /= part;
    if (::mkdir(at.c_str(), 0777) != 0 && errno != EEXIST) return errno;
  }
  return 0;
}

void sync_dir(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);  // durability only: the files are in place whatever it returns
  ::close(fd);
}

}  // namespace

OutputSet::OutputSet(const std::vector<std::string>& reads) {
  for (const auto& path : reads) {
    if (path.empty()) continue;
    Input in;
    in.shown = path;
    in.resolved = resolved_path(path);
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) {
      in.exists = true;
      in.dev = st.st_dev;
      in.ino = st.st_ino;
    }
    inputs_.push_back(std::move(in));
  }
}

void OutputSet::check_not_input(const std::string& shown) const {
  const std::string r = resolved_path(shown);
  struct stat st {};
  const bool exists = ::stat(shown.c_str(), &st) == 0;
  for (const auto& in : inputs_) {
    if (r == in.resolved || (exists && in.exists && st.st_dev == in.dev && st.st_ino == in.ino)) {
      throw UsageError(shown + ": would overwrite the input " + in.shown +
                       " (a command never writes over a file it reads); nothing was written");
    }
  }
}

void OutputSet::check_writable_file(const std::string& shown) const {
  const fs::path abs = absolute_path(shown);
  const std::string name = fs::path(shown).filename().string();
  if (name.empty() || name == "." || name == "..") throw UsageError(shown + ": not a file name");
  check_not_input(shown);
  struct stat st {};
  if (::stat(abs.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
    throw UsageError(shown + ": is a directory; nothing was written");
  }
  check_access(existing_ancestor(abs, shown, "cannot be written"), shown, "cannot be written");
}

OutputSet& OutputSet::expect_file(const std::string& path) {
  check_writable_file(path);
  const std::string r = resolved_path(path);
  for (const auto& e : expected_) {
    if (e == r) throw UsageError(path + ": would be written twice by this command");
  }
  expected_.push_back(r);
  return *this;
}

OutputSet& OutputSet::expect_dir(const std::string& dir) {
  if (dir.empty()) throw UsageError("-o: an output directory is required");
  const fs::path abs = absolute_path(dir);
  struct stat st {};
  if (::stat(abs.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) throw UsageError(dir + ": exists and is not a directory");
    check_access(abs, dir, "cannot be written");
    return *this;
  }
  check_access(existing_ancestor(abs / "x", dir, "cannot create the output directory"), dir,
               "cannot create the output directory");
  return *this;
}

OutputSet& OutputSet::expect_tree(const std::string& dir) {
  expect_dir(dir);
  const std::string r = resolved_path(dir);
  for (const auto& in : inputs_) {
    if (inside(in.resolved, r)) {
      throw UsageError(dir + ": this command fills the folder, and the input " + in.shown +
                       " lies in it; move the input or choose another output directory");
    }
  }
  return *this;
}

void OutputSet::Stream::flush() {
  std::size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t n = ::write(fd, buffer_.data() + done, buffer_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : EIO;
      throw UsageError(shown + ": cannot be written (" + reason(err) + "); nothing was written");
    }
    done += static_cast<std::size_t>(n);
  }
  buffer_.clear();
}

const std::string& OutputSet::Stream::writer_path() {
  flush();
  if (fd >= 0) ::close(fd);
  fd = -1;
  ::unlink(file.c_str());
  handed_over = true;
  return file;
}

void OutputSet::Stream::finish() {
  if (handed_over) {
    // The writer closed the file; it is flushed to disk here as a stream is.
    fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw UsageError(shown + ": cannot be written (" + reason(errno) + "); nothing was written");
    handed_over = false;
  }
  flush();
  if (::fsync(fd) != 0) throw UsageError(shown + ": cannot be written (" + reason(errno) + "); nothing was written");
  const int closed = ::close(fd);
  fd = -1;
  if (closed != 0) throw UsageError(shown + ": cannot be written (" + reason(errno) + "); nothing was written");
}

OutputSet::Stream& OutputSet::stream(const std::string& path) {
  // Expected before the work, as a command does, or now.
  const std::string r = resolved_path(path);
  if (std::find(expected_.begin(), expected_.end(), r) == expected_.end()) {
    expect_file(path);
  } else {
    check_writable_file(path);
  }
  // As in commit(): over a file-size limit the write fails with EFBIG, reported and removed.
  std::signal(SIGXFSZ, SIG_IGN);
  auto s = std::make_unique<Stream>();
  s->shown = path;
  // Beside the target (its deepest existing folder): commit() moves it without copying.
  const fs::path dir = existing_ancestor(absolute_path(path), path, "cannot be written");
  std::string name = (dir / ".sappo-staging-XXXXXX").string();
  if (::mkdtemp(name.data()) == nullptr) {
    throw UsageError(path + ": cannot be written: no temporary folder can be made in " + dir.string() + " (" +
                     reason(errno) + "); nothing was written");
  }
  s->dir = name;
  s->file = name + "/stream";
  s->fd = ::open(s->file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (s->fd < 0) {
    const int err = errno;
    std::error_code ec;
    fs::remove_all(s->dir, ec);
    throw UsageError(path + ": cannot be written (" + reason(err) + "); nothing was written");
  }
  streams_.push_back(std::move(s));
  files_.push_back({path, {}, streams_.back().get()});
  return *streams_.back();
}

void OutputSet::remove_streams() {
  for (auto& s : streams_) {
    if (s->fd >= 0) ::close(s->fd);
    s->fd = -1;
    std::error_code ec;
    fs::remove_all(s->dir, ec);
    if (ec) std::cerr << "sappo: warning: " << s->dir << ": temporary folder left behind (" << ec.message() << ")\n";
  }
  streams_.clear();
}

OutputSet::~OutputSet() { remove_streams(); }

void OutputSet::add(const std::string& path, std::string bytes) { files_.push_back({path, std::move(bytes)}); }

void OutputSet::add_in(const std::string& dir, std::vector<std::pair<std::string, std::string>> files) {
  for (auto& [name, bytes] : files) add((fs::path(dir) / name).string(), std::move(bytes));
}

// commit()'s work on the files it took from the set, step by step: check the targets again,
// group them by the directory they are staged in, stage them, put them in place (or put the
// previous files back).
class OutputSet::Commit {
 public:
  Commit(const OutputSet& set, std::vector<File> files) : set_(set), files_(std::move(files)) {}
  void check_targets();
  void plan_moves();
  void stage();
  void place();
  void finish() const;

 private:
  // One temporary folder in each deepest existing directory above the targets: a rename from
  // it never crosses a filesystem, and a folder that does not exist yet is moved in whole.
  struct Group {
    fs::path dir, stage;
    std::string first_shown;  // names the group in a message
  };
  struct Move {
    std::size_t group;
    fs::path from, to, backup;
    std::string shown;
    bool is_dir = false, replaced = false, backup_by_link = false, placed = false;
  };
  void stage_file(std::size_t i);
  int put_in_place(std::size_t k);
  std::string roll_back(std::size_t count);
  void remove_stages() const;
  [[noreturn]] void fail(const std::string& shown, const std::string& what, int err) const;

  const OutputSet& set_;
  std::vector<File> files_;
  std::vector<fs::path> abs_;
  std::vector<Group> groups_;
  std::vector<Move> moves_;
  std::vector<std::pair<std::size_t, fs::path>> staged_;  // (group, path relative to it)
};

// Everything is checked again: the filesystem may have changed during the work.
void OutputSet::Commit::check_targets() {
  std::set<std::string> targets;
  abs_.resize(files_.size());
  for (std::size_t i = 0; i < files_.size(); ++i) {
    set_.check_writable_file(files_[i].shown);
    abs_[i] = absolute_path(files_[i].shown);
    if (!targets.insert(abs_[i].string()).second)
      throw UsageError(files_[i].shown + ": would be written twice by this command");
  }
  for (std::size_t i = 0; i < files_.size(); ++i) {
    for (fs::path up = abs_[i].parent_path(); up != up.parent_path(); up = up.parent_path()) {
      if (targets.count(up.string())) {
        throw UsageError(up.string() + ": this command would write it both as a file and as a folder of " +
                         files_[i].shown);
      }
    }
  }
}

// The groups, where each file is staged in its group, and the moves that put them in place:
// one per name below a group's directory (a folder not there yet is one move).
void OutputSet::Commit::plan_moves() {
  std::map<std::string, std::size_t> group_of;
  std::map<std::string, std::size_t> move_of;
  staged_.resize(files_.size());
  for (std::size_t i = 0; i < files_.size(); ++i) {
    const fs::path dir = existing_ancestor(abs_[i], files_[i].shown, "cannot be written");
    const auto [at, fresh] = group_of.emplace(dir.string(), groups_.size());
    if (fresh) groups_.push_back({dir, {}, files_[i].shown});
    const fs::path rel = abs_[i].lexically_relative(dir);
    staged_[i] = {at->second, rel};
    const fs::path first = *rel.begin();
    const std::string key = (dir / first).string();
    if (move_of.count(key)) continue;
    move_of[key] = moves_.size();
    Move m;
    m.group = at->second;
    m.to = dir / first;
    m.is_dir = rel.begin() != rel.end() && std::next(rel.begin()) != rel.end();
    fs::path shown = fs::path(files_[i].shown).lexically_normal();
    for (auto it = std::next(rel.begin()); it != rel.end(); ++it) shown = shown.parent_path();
    m.shown = shown.string();
    moves_.push_back(std::move(m));
  }
}

void OutputSet::Commit::remove_stages() const {
  for (const auto& g : groups_) {
    std::error_code ec;
    if (!g.stage.empty()) fs::remove_all(g.stage, ec);
    if (ec)
      std::cerr << "sappo: warning: " << g.stage.string() << ": temporary folder left behind (" << ec.message()
                << ")\n";
  }
}

void OutputSet::Commit::fail(const std::string& shown, const std::string& what, int err) const {
  remove_stages();
  throw UsageError(shown + ": " + what + " (" + reason(err) + "); nothing was written");
}

// Stage every file: on any failure nothing staged is left.
void OutputSet::Commit::stage() {
  try {
    for (auto& g : groups_) {
      std::string name = (g.dir / ".sappo-staging-XXXXXX").string();
      if (::mkdtemp(name.data()) == nullptr) {
        const int err = errno;
        fail(g.first_shown, "cannot be written: no temporary folder can be made in " + g.dir.string(), err);
      }
      g.stage = name;
    }
    for (std::size_t i = 0; i < files_.size(); ++i) stage_file(i);
  } catch (const UsageError&) {
    throw;
  } catch (...) {
    remove_stages();
    throw;
  }
}

void OutputSet::Commit::stage_file(std::size_t i) {
  const File& file = files_[i];
  const auto& [group, rel] = staged_[i];
  const fs::path stage = groups_[group].stage / "new";
  if (const int err = make_dirs(groups_[group].stage, "new" / rel.parent_path()))
    fail(file.shown, "cannot be written", err);
  if (file.stream) {
    // Written already: finished, then moved into the stage with the others.
    try {
      file.stream->finish();
    } catch (const UsageError&) {
      remove_stages();
      throw;
    }
    if (::rename(file.stream->file.c_str(), (stage / rel).c_str()) != 0) fail(file.shown, "cannot be written", errno);
  } else if (const int err = write_new_file(stage / rel, file.bytes)) {
    fail(file.shown, "cannot be written", err);
  }
}

// Put them in place, in order; the file each replaces is kept aside until all are in place.
void OutputSet::Commit::place() {
  for (std::size_t k = 0; k < moves_.size(); ++k) {
    if (const int err = put_in_place(k)) {
      const Move& m = moves_[k];
      const std::string note = roll_back(k);
      if (!note.empty()) throw UsageError(m.shown + ": cannot be put in place (" + reason(err) + ")" + note);
      remove_stages();
      throw UsageError(m.shown + ": cannot be put in place (" + reason(err) + "); nothing was written");
    }
    moves_[k].placed = true;
  }
}

// Move k into place, the file it replaces kept aside: errno when it cannot be (its target as it
// was); throws when the target can be neither replaced nor restored.
int OutputSet::Commit::put_in_place(std::size_t k) {
  Move& m = moves_[k];
  const Group& g = groups_[m.group];
  // The new files under stage/new/, the replaced ones under stage/old/: no name can clash.
  m.from = g.stage / "new" / m.to.filename();
  int err = 0;
  struct stat st {};
  const bool exists = ::lstat(m.to.c_str(), &st) == 0;
  if (m.is_dir && exists) {
    err = EEXIST;  // it appeared during the work; a rename would replace it if empty
  } else if (exists && S_ISDIR(st.st_mode)) {
    err = EISDIR;  // the same: a directory must never go into the backups that are deleted
  } else if (exists) {
    m.backup = g.stage / "old" / std::to_string(k);
    if (::mkdir((g.stage / "old").c_str(), 0700) != 0 && errno != EEXIST) err = errno;
  }
  if (err == 0 && exists) {
    if (::link(m.to.c_str(), m.backup.c_str()) == 0) {
      m.backup_by_link = true;
      m.replaced = true;
    } else if (::rename(m.to.c_str(), m.backup.c_str()) == 0) {
      m.replaced = true;
    } else {
      err = errno;
    }
  }
  if (err == 0 && ::rename(m.from.c_str(), m.to.c_str()) != 0) {
    err = errno;
    if (m.replaced && !m.backup_by_link && ::rename(m.backup.c_str(), m.to.c_str()) != 0) {
      const std::string note =
          "; " + m.shown + " could not be restored, its previous content is in " + m.backup.string();
      const std::string rest = roll_back(k);
      throw UsageError(m.shown + ": cannot be put in place (" + reason(err) + ")" + note + rest);
    }
  }
  return err;
}

// The first `count` moves undone, last first: what could not be restored, for the message.
std::string OutputSet::Commit::roll_back(std::size_t count) {
  std::string note;
  for (std::size_t k = count; k-- > 0;) {
    Move& m = moves_[k];
    if (!m.placed) continue;
    int bad = 0;
    if (m.is_dir) {
      std::error_code ec;
      if (::rename(m.to.c_str(), m.from.c_str()) != 0 && fs::remove_all(m.to, ec) == static_cast<std::uintmax_t>(-1))
        bad = ec.value();
    } else if (m.replaced) {
      if (::rename(m.backup.c_str(), m.to.c_str()) != 0) bad = errno;
    } else if (::unlink(m.to.c_str()) != 0) {
      bad = errno;
    }
    if (bad != 0) {
      note += "; " + m.shown + " could not be restored (" + reason(bad) + ")";
      if (m.replaced) note += ", its previous content is in " + m.backup.string();
    }
  }
  return note;
}

void OutputSet::Commit::finish() const {
  remove_stages();  // with the previous files kept aside
  for (const auto& g : groups_) sync_dir(g.dir);
}

void OutputSet::commit() {
  Commit work(*this, std::move(files_));
  files_.clear();
  expected_.clear();
  // The streams' folders go whatever happens below: their files are moved into the stage.
  struct Cleanup {
    OutputSet* set;
    ~Cleanup() { set->remove_streams(); }
  } cleanup{this};
  // Over a file-size limit (ulimit -f) the kernel would kill the tool mid-way with SIGXFSZ; ignored,
  // the write fails with EFBIG, which is reported and rolled back like a full disk.
  std::signal(SIGXFSZ, SIG_IGN);
  work.check_targets();
  work.plan_moves();
  work.stage();
  work.place();
  work.finish();
}

}  // namespace sappo::cli
