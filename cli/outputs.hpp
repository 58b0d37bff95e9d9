// The files one run of a command writes: never over a file the command reads, and all of them
// or none. A command names its inputs and the outputs it will write before the long work (so a
// mistake costs nothing), adds the bytes when it has them, and commits:
//
//   OutputSet out({args->plan, args->beacons});  out.expect_file(args->out);   // before the work
//   out.add(args->out, bytes);                   out.commit();                 // after it
//
// commit() writes every file into a temporary folder beside its target (same filesystem),
// checking each write, fsync and close; then renames them into place in order, keeping each
// file it replaces aside until all renames succeeded. On any failure it puts the previous files
// back, removes everything it staged (no empty folder stays) and throws a UsageError that names
// the file and the reason from errno. The guarantee is stated in README "Files the tool writes".
#pragma once

#include <sys/types.h>

#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sappo::cli {

class OutputSet {
 public:
  // `reads`: every file the command reads (empty strings, for inputs not given, are skipped).
  explicit OutputSet(const std::vector<std::string>& reads);
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // Checks now, before the work, that `path` can be written: it is not an input (same resolved
  // path, or same device and inode: a hard link or a symbolic link to an input counts), not a
  // directory, not expected twice, and lies in a directory that is or can be made (nothing is
  // created). Throws UsageError otherwise.
  OutputSet& expect_file(const std::string& path);
  // The same for a directory the command writes into (created if missing).
  OutputSet& expect_dir(const std::string& dir);
  // A directory the command fills with files named only after the work (plan's maps/): no
  // input may lie inside it.
  OutputSet& expect_tree(const std::string& dir);

  // An output written as the work goes (a long log, positions.csv): its bytes go straight
  // into a file staged beside the target, which commit() puts in place with the others; a
  // failure, or an exception before commit(), leaves nothing. Checked as expect_file(). The
  // stream lives until commit() or the set's end.
  class Stream {
   public:
    void write(std::string_view bytes) {
      buffer_.append(bytes.data(), bytes.size());
      if (buffer_.size() >= kFlushBytes) flush();
    }
    std::string& buffer() { return buffer_; }  // append, then call written()
    void written() {
      if (buffer_.size() >= kFlushBytes) flush();
    }
    // For a library that writes a whole file itself (libzip, writing the exported home): the
    // path of the staged file, which that writer creates or replaces; commit() puts it in place
    // like any stream. Nothing may be written through the stream afterwards.
    const std::string& writer_path();

   private:
    friend class OutputSet;
    static constexpr std::size_t kFlushBytes = 1u << 20;
    void flush();                  // throws UsageError naming the file and the reason
    void finish();                 // flush, fsync, close
    std::string shown, dir, file;  // the target as shown; the staging folder and the file in it
    int fd = -1;
    bool handed_over = false;
    std::string buffer_;
  };
  Stream& stream(const std::string& path);
  ~OutputSet();

  // The bytes of one output; `path` as the user will see it in messages.
  void add(const std::string& path, std::string bytes);
  // dir/name for each (name, bytes): a command's output directory.
  void add_in(const std::string& dir, std::vector<std::pair<std::string, std::string>> files);
  std::size_t size() const { return files_.size(); }

  // Checks every added file again as expect_file does, then writes all of them or none (above).
  // Throws UsageError. The set is empty afterwards either way.
  void commit();

 private:
  struct Input {
    std::string shown;     // as the user gave it
    std::string resolved;  // absolute, symbolic links resolved
    bool exists = false;
    dev_t dev = 0;
    ino_t ino = 0;
  };
  struct File {
    std::string shown;
    std::string bytes;
    Stream* stream = nullptr;  // written already, into stream->file
  };
  // Throws when `path` names an input, or an output already expected.
  void check_not_input(const std::string& shown) const;
  void check_writable_file(const std::string& shown) const;

  std::vector<Input> inputs_;
  std::vector<std::string> expected_;  // resolved paths of the outputs expected so far
  std::vector<File> files_;
  std::vector<std::unique_ptr<Stream>> streams_;
  void remove_streams();
  class Commit;  // commit()'s steps (outputs.cpp)
};

}  // namespace sappo::cli
