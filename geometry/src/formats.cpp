#include "formats.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "ring_checks.hpp"
#include "sappo/geometry/limits.hpp"
#include "sappo/geometry/text.hpp"

namespace sappo::geometry {
namespace detail {

void check_format(const Node& root, std::string_view format) {
  const std::string got = root.at("format").string();
  if (got != format) {
    root.at("format").fail("must be \"" + std::string(format) + "\", got \"" + got + "\"");
  }
  const Node version = root.at("version");
  if (!version.json().is_number_integer() || version.integer() != 1) {
    version.fail("unsupported version " + version.json().dump() + " (this tool reads version 1)");
  }
}

double positive(const Node& node) {
  const double v = node.number();
  if (!(v > 0)) node.fail("must be greater than 0, got " + num(v));
  return v;
}

}  // namespace detail

// A message may quote what the user wrote (a key, a name): shown with its control characters
// escaped, so that it is one line on the terminal and cannot move the cursor.
std::string Diagnostic::str() const { return printable(file) + ": " + printable(path) + ": " + printable(message); }

std::optional<std::string> read_text_file(const std::string& path) {
  auto read = read_input_file(path, limits::kMaxCsvFileBytes);
  return read.value;
}

namespace {

std::string file_kind(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a plain file";
}

std::string mib(double bytes) { return general(bytes / (1024.0 * 1024.0), 4) + " MiB"; }

}  // namespace

Result<int> open_input_file(const std::string& path, std::size_t max_bytes) {
  auto fail = [&](const std::string& why) { return Result<int>::failure({path, "(file)", why}); };
  // O_NONBLOCK: opening a FIFO with no writer must not wait; fstat then says what it is.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return fail(std::string("cannot be read (") + std::strerror(errno) + ")");
  struct stat st {};
  std::string why;
  if (::fstat(fd, &st) != 0) {
    why = std::string("cannot be read (") + std::strerror(errno) + ")";
  } else if (!S_ISREG(st.st_mode)) {
    why = "not a regular file (" + file_kind(st.st_mode) + ")";
  } else if (static_cast<std::size_t>(st.st_size) > max_bytes) {
    why = "the file has " + mib(static_cast<double>(st.st_size)) + ", more than the limit of " +
          mib(static_cast<double>(max_bytes)) + " for this kind of input";
  }
  if (!why.empty()) {
    ::close(fd);
    return fail(why);
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  return Result<int>::success(fd);
}

Result<std::string> read_input_file(const std::string& path, std::size_t max_bytes) {
  auto fail = [&](const std::string& why) { return Result<std::string>::failure({path, "(file)", why}); };
  // O_NONBLOCK: opening a FIFO with no writer must not wait; fstat then says what it is.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return fail(std::string("cannot be read (") + std::strerror(errno) + ")");
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) return fail(std::string("cannot be read (") + std::strerror(errno) + ")");
  if (!S_ISREG(st.st_mode)) return fail("not a regular file (" + file_kind(st.st_mode) + ")");
  const auto size = static_cast<std::size_t>(st.st_size);
  if (size > max_bytes) {
    return fail("the file has " + mib(static_cast<double>(size)) + ", more than the limit of " +
                mib(static_cast<double>(max_bytes)) + " for this kind of input");
  }
  // A regular file does not block; clear the flag anyway so that reads behave as usual.
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  std::string text;
  text.resize(size);
  std::size_t got = 0;
  while (got < size) {
    const ssize_t n = ::read(fd, text.data() + got, size - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return fail(std::string("cannot be read (") + std::strerror(errno) + ")");
    if (n == 0) break;  // the file shrank while being read: take what is there
    got += static_cast<std::size_t>(n);
  }
  text.resize(got);
  // Grown meanwhile: one more byte says so without reading the rest (nothing is dropped).
  char extra;
  if (got == size && ::read(fd, &extra, 1) == 1) return fail("changed while being read");
  return Result<std::string>::success(std::move(text));
}

namespace limits {

std::string over_limit(std::string_view what, double value, double limit) {
  return "has " + general(value, 12) + " " + std::string(what) + ", more than the limit of " + general(limit, 12);
}

}  // namespace limits

namespace {

// The length of the valid UTF-8 sequence starting at text[i] (overlong forms, surrogates and
// code points past U+10FFFF refused), or 0 when none starts there.
std::size_t utf8_sequence(std::string_view text, std::size_t i) {
  const auto c = static_cast<unsigned char>(text[i]);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  std::uint32_t cp = 0;
  if ((c & 0xE0) == 0xC0)
    n = 2, cp = c & 0x1F;
  else if ((c & 0xF0) == 0xE0)
    n = 3, cp = c & 0x0F;
  else if ((c & 0xF8) == 0xF0)
    n = 4, cp = c & 0x07;
  else
    return 0;
  if (i + n > text.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    const auto d = static_cast<unsigned char>(text[i + k]);
    if ((d & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (d & 0x3F);
  }
  const std::uint32_t least[] = {0, 0, 0x80, 0x800, 0x10000};
  if (cp < least[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return n;
}

}  // namespace

std::string name_problem(std::string_view name) {
  for (std::size_t i = 0; i < name.size();) {
    const std::size_t n = utf8_sequence(name, i);
    if (n == 0) return "must be valid UTF-8 text: byte " + std::to_string(i) + " is " + printable(name.substr(i, 1));
    i += n;
  }
  if (name.size() > limits::kMaxNameBytes) {
    return "a name of at most " + std::to_string(limits::kMaxNameBytes) + " bytes, got " + std::to_string(name.size());
  }
  for (std::size_t i = 0; i < name.size(); ++i) {
    const auto c = static_cast<unsigned char>(name[i]);
    // C0 controls, DEL, and the C1 controls U+0080..U+009F (UTF-8 C2 80..C2 9F: U+009B is CSI).
    const bool c1 = c == 0xC2 && i + 1 < name.size() && static_cast<unsigned char>(name[i + 1]) >= 0x80 &&
                    static_cast<unsigned char>(name[i + 1]) <= 0x9F;
    if (c < 0x20 || c == 0x7f || c1) {
      return "must not contain control characters (a newline, a tab or a terminal escape): "
             "byte " +
             std::to_string(i) + " is " + printable(name.substr(i, c1 ? 2 : 1));
    }
  }
  return {};
}

std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  static const char hex[] = "0123456789abcdef";
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    const auto c = static_cast<unsigned char>(ch);
    const auto next = i + 1 < text.size() ? static_cast<unsigned char>(text[i + 1]) : 0u;
    if (c == 0xC2 && next >= 0x80 && next <= 0x9F) {  // a C1 control, as \u0080..\u009f
      out += "\\u00";
      out += hex[next >> 4];
      out += hex[next & 15];
      ++i;
    } else if (c >= 0x80) {
      // A byte of no valid UTF-8 sequence is shown as \xNN: a lone 0x9b is a CSI to some terminals.
      const std::size_t n = utf8_sequence(text, i);
      if (n == 0) {
        out += "\\x";
        out += hex[c >> 4];
        out += hex[c & 15];
      } else {
        out.append(text.substr(i, n));
        i += n - 1;
      }
    } else if (c >= 0x20 && c != 0x7f) {
      out += ch;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

}  // namespace sappo::geometry
