#include "archive.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "model.hpp"
#include "sappo/geometry/limits.hpp"
#include "sappo/geometry/text.hpp"
#include "sappo/sweethome/home.hpp"

namespace sappo::sweethome::detail {
namespace {

std::string mib(std::uint64_t bytes) {
  return geometry::general(static_cast<double>(bytes) / (1024.0 * 1024.0), 4) + " MiB";
}

[[noreturn]] void corrupt(const std::string& source, const std::string& where, const std::string& why) {
  throw HomeError({source, where, "corrupt zip archive (" + why + ")"});
}

std::string entry_where(const Archive::Entry& e) { return "zip entry '" + e.name + "'"; }

// A file descriptor that closes itself.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

// Opens `path` for reading as a regular file no larger than `max_bytes`; the reason otherwise.
Fd open_regular(const std::string& path, std::uint64_t max_bytes, std::uint64_t* size) {
  Fd f;
  // O_NONBLOCK: a FIFO with no writer must not hang the open; fstat then says what it is.
  f.fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (f.fd < 0) throw HomeError({path, "(file)", std::string("cannot be read (") + std::strerror(errno) + ")"});
  struct stat st {};
  if (::fstat(f.fd, &st) != 0)
    throw HomeError({path, "(file)", std::string("cannot be read (") + std::strerror(errno) + ")"});
  if (S_ISDIR(st.st_mode)) throw HomeError({path, "(file)", "not a regular file (a directory)"});
  if (S_ISFIFO(st.st_mode)) throw HomeError({path, "(file)", "not a regular file (a FIFO)"});
  if (S_ISCHR(st.st_mode)) throw HomeError({path, "(file)", "not a regular file (a character device)"});
  if (!S_ISREG(st.st_mode)) throw HomeError({path, "(file)", "not a regular file"});
  if (static_cast<std::uint64_t>(st.st_size) > max_bytes) {
    throw HomeError({path, "(file)",
                     "the file has " + mib(static_cast<std::uint64_t>(st.st_size)) + ", more than the limit of " +
                         mib(max_bytes) + " for a home"});
  }
  ::fcntl(f.fd, F_SETFL, ::fcntl(f.fd, F_GETFL) & ~O_NONBLOCK);
  *size = static_cast<std::uint64_t>(st.st_size);
  return f;
}

std::string read_fd(const Fd& f, const std::string& path, std::uint64_t n) {
  std::string out(static_cast<std::size_t>(n), '\0');
  std::size_t got = 0;
  while (got < out.size()) {
    const ssize_t r = ::read(f.fd, out.data() + got, out.size() - got);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) throw HomeError({path, "(file)", std::string("cannot be read (") + std::strerror(errno) + ")"});
    if (r == 0) break;
    got += static_cast<std::size_t>(r);
  }
  out.resize(got);
  return out;
}

}  // namespace

std::string zip_code_text(int code) {
  zip_error_t error;
  zip_error_init_with_code(&error, code);
  std::string why = zip_error_strerror(&error);
  zip_error_fini(&error);
  return why;
}

Archive::Archive(zip_t* zip, std::string source) : zip_(zip, &zip_discard), source_(std::move(source)) {}

Archive Archive::open_file(const std::string& path) {
  std::uint64_t size = 0;
  { Fd check = open_regular(path, limits::kMaxHomeFileBytes, &size); }
  int code = 0;
  // ZIP_CHECKCONS: a truncated or damaged archive is refused here, not half read.
  zip_t* za = zip_open(path.c_str(), ZIP_RDONLY | ZIP_CHECKCONS, &code);
  if (!za) corrupt(path, "zip", zip_code_text(code));
  Archive a(za, path);
  a.file_bytes_ = size;
  a.list();
  return a;
}

Archive Archive::open_bytes(std::string_view bytes, const std::string& source) {
  if (bytes.size() > limits::kMaxHomeFileBytes) {
    throw HomeError({source, "(file)", "more than the limit of " + mib(limits::kMaxHomeFileBytes) + " for a home"});
  }
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* src = zip_source_buffer_create(bytes.data(), bytes.size(), 0, &error);
  if (!src) corrupt(source, "zip", zip_error_strerror(&error));
  zip_t* za = zip_open_from_source(src, ZIP_RDONLY | ZIP_CHECKCONS, &error);
  if (!za) {
    const std::string why = zip_error_strerror(&error);
    zip_source_free(src);
    zip_error_fini(&error);
    corrupt(source, "zip", why);
  }
  Archive a(za, source);
  a.file_bytes_ = bytes.size();
  a.list();
  return a;
}

void Archive::list() {
  zip_t* za = zip_.get();
  const zip_int64_t count = zip_get_num_entries(za, 0);
  if (count < 0) corrupt(source_, "zip", zip_strerror(za));
  if (static_cast<std::uint64_t>(count) > limits::kMaxZipEntries) {
    throw HomeError({source_, "zip",
                     geometry::limits::over_limit("entries", static_cast<double>(count),
                                                  static_cast<double>(limits::kMaxZipEntries))});
  }
  entries_.reserve(static_cast<std::size_t>(count));
  for (zip_int64_t i = 0; i < count; ++i) {
    zip_stat_t st;
    zip_stat_init(&st);
    if (zip_stat_index(za, static_cast<zip_uint64_t>(i), 0, &st) != 0) {
      corrupt(source_, "zip entry " + std::to_string(i + 1), zip_strerror(za));
    }
    Entry e;
    e.name = (st.valid & ZIP_STAT_NAME) && st.name ? st.name : "";
    e.size = (st.valid & ZIP_STAT_SIZE) ? st.size : 0;
    e.compressed_size = (st.valid & ZIP_STAT_COMP_SIZE) ? st.comp_size : 0;
    e.stored = (st.valid & ZIP_STAT_COMP_METHOD) && st.comp_method == ZIP_CM_STORE;
    e.mtime = (st.valid & ZIP_STAT_MTIME) ? st.mtime : 0;
    // What the directory claims is checked against what the file can hold before anything is
    // read: a stored entry holds what it declares, and no entry is larger than the archive.
    if (e.compressed_size > file_bytes_) {
      corrupt(source_, entry_where(e),
              "it declares " + mib(e.compressed_size) + " of compressed data in a file of " + mib(file_bytes_));
    }
    if (e.stored && e.size != e.compressed_size) {
      corrupt(source_, entry_where(e),
              "a stored entry that declares " + std::to_string(e.size) + " bytes but holds " +
                  std::to_string(e.compressed_size));
    }
    // Sweet Home 3D never encrypts; an encrypted entry could be neither read nor copied.
    if ((st.valid & ZIP_STAT_ENCRYPTION_METHOD) && st.encryption_method != ZIP_EM_NONE) {
      throw HomeError({source_, entry_where(e), "an encrypted entry: a Sweet Home 3D home holds none"});
    }
    if (e.size > limits::kMaxZipEntryBytes) {
      throw HomeError({source_, entry_where(e),
                       "declares " + mib(e.size) + " uncompressed, more than the limit of " +
                           mib(limits::kMaxZipEntryBytes) + " for an entry"});
    }
    entries_.push_back(std::move(e));
  }
}

std::optional<std::size_t> Archive::find(std::string_view name) const {
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (entries_[i].name == name) return i;
  }
  return std::nullopt;
}

template <class Sink>
void Archive::stream(std::size_t index, Sink&& sink) const {
  const Entry& e = entries_.at(index);
  zip_file_t* f = zip_fopen_index(zip_.get(), index, 0);
  if (!f) corrupt(source_, entry_where(e), zip_strerror(zip_.get()));
  std::unique_ptr<zip_file_t, decltype(&zip_fclose)> file(f, &zip_fclose);
  // One byte beyond what it declares is enough to know that it lies; libzip checks the CRC
  // when a read reaches the end of the data.
  std::vector<char> chunk(std::size_t{1} << 16);
  std::uint64_t total = 0;
  while (true) {
    const zip_int64_t got = zip_fread(f, chunk.data(), chunk.size());
    if (got < 0) corrupt(source_, entry_where(e), zip_file_strerror(f));
    if (got == 0) break;
    total += static_cast<std::uint64_t>(got);
    if (total > e.size) {
      corrupt(source_, entry_where(e), "it holds more than the " + std::to_string(e.size) + " bytes it declares");
    }
    sink(std::string_view(chunk.data(), static_cast<std::size_t>(got)));
  }
  if (total != e.size) {
    corrupt(source_, entry_where(e),
            "it holds " + std::to_string(total) + " bytes, not the " + std::to_string(e.size) + " it declares");
  }
}

std::string Archive::read(std::size_t index, std::uint64_t cap, std::string_view cap_rule) const {
  const Entry& e = entries_.at(index);
  if (e.size > cap) {
    throw HomeError({source_, entry_where(e), "declares " + mib(e.size) + ", " + std::string(cap_rule)});
  }
  std::string out;
  out.reserve(static_cast<std::size_t>(e.size));
  stream(index, [&](std::string_view bytes) { out.append(bytes); });
  return out;
}

void Archive::verify(std::size_t index) const {
  stream(index, [](std::string_view) {});
}

std::string home_xml_of(const Archive& archive) {
  if (auto i = archive.find("Home.xml")) {
    return archive.read(*i, limits::kMaxHomeXmlBytes,
                        "more than the limit of " + mib(limits::kMaxHomeXmlBytes) + " for a Home.xml");
  }
  if (archive.find("Home")) {
    throw HomeError({archive.source(), "zip",
                     "holds no Home.xml, only a serialized 'Home' entry (saved by Sweet Home 3D before version 5.3): "
                     "open it and save it again with Sweet Home 3D 5.3 or later"});
  }
  throw HomeError({archive.source(), "zip", "holds no Home.xml entry: not a Sweet Home 3D home"});
}

OpenedHome open_home_file(const std::string& path) {
  OpenedHome home;
  if (is_zip(read_head(path, 4))) {
    home.archive.emplace(Archive::open_file(path));
    home.xml = home_xml_of(*home.archive);
  } else {
    home.xml = read_xml_file(path);
  }
  return home;
}

OpenedHome open_home_bytes(std::string_view bytes, const std::string& source) {
  OpenedHome home;
  if (is_zip(bytes)) {
    home.archive.emplace(Archive::open_bytes(bytes, source));
    home.xml = home_xml_of(*home.archive);
  } else if (bytes.size() > limits::kMaxHomeXmlBytes) {
    throw HomeError({source, "(file)", "more than the limit of " + mib(limits::kMaxHomeXmlBytes) + " for a Home.xml"});
  } else {
    home.xml = std::string(bytes);
  }
  return home;
}

std::string read_head(const std::string& path, std::size_t n) {
  std::uint64_t size = 0;
  const Fd f = open_regular(path, limits::kMaxHomeFileBytes, &size);
  return read_fd(f, path, std::min<std::uint64_t>(n, size));
}

std::string read_xml_file(const std::string& path) {
  std::uint64_t size = 0;
  const Fd f = open_regular(path, limits::kMaxHomeFileBytes, &size);
  if (size > limits::kMaxHomeXmlBytes) {
    throw HomeError({path, "(file)",
                     "the file has " + mib(size) + ", more than the limit of " + mib(limits::kMaxHomeXmlBytes) +
                         " for a Home.xml"});
  }
  return read_fd(f, path, size);
}

}  // namespace sappo::sweethome::detail
