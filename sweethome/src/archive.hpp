// Home files through libzip (internal header): a .sh3d is a zip whose `Home.xml` entry
// describes the home and whose other entries hold its models, textures and icons. Nothing here
// trusts a size the archive states: the archive is read from its file as needed (a 1 GiB model
// is never loaded), Home.xml is streamed under a running cap and its CRC is checked, and an
// export copies the entries it does not change as their raw compressed bytes.
#pragma once

#include <zip.h>

#include <cstdint>
#include <ctime>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sappo::sweethome::detail {

// libzip's text for an error code that zip_open returns.
std::string zip_code_text(int code);

inline bool is_zip(std::string_view bytes) { return bytes.size() >= 4 && bytes.substr(0, 4) == "PK\x03\x04"; }

// An open zip archive, read-only; every failure throws HomeError naming the source.
class Archive {
 public:
  // The file at `path`, read from disk as entries are asked for.
  static Archive open_file(const std::string& path);
  // Bytes in memory, which must outlive the archive (the fuzzers, the tests).
  static Archive open_bytes(std::string_view bytes, const std::string& source);

  struct Entry {
    std::string name;
    std::uint64_t size = 0;             // declared, uncompressed
    std::uint64_t compressed_size = 0;  // declared
    bool stored = false;                // not compressed
    std::time_t mtime = 0;
  };
  // Every entry in archive order, each checked against the limits (count, declared sizes).
  const std::vector<Entry>& entries() const { return entries_; }
  std::optional<std::size_t> find(std::string_view name) const;
  // An entry's bytes, at most `cap` of them: streamed in chunks, refused as soon as it holds
  // more than `cap` or than it declares, and its CRC checked at the end.
  std::string read(std::size_t index, std::uint64_t cap, std::string_view cap_rule) const;
  // Reads an entry through to its end without keeping it, for its size and CRC: what libzip
  // checks when it copies a stored entry, checked first so that a failure names the entry.
  void verify(std::size_t index) const;
  zip_t* handle() const { return zip_.get(); }
  const std::string& source() const { return source_; }

 private:
  Archive(zip_t* zip, std::string source);
  void list();
  // Streams an entry's bytes to `sink` in chunks, with the checks read() describes.
  template <class Sink>
  void stream(std::size_t index, Sink&& sink) const;
  std::unique_ptr<zip_t, decltype(&zip_discard)> zip_;
  std::string source_;
  std::uint64_t file_bytes_ = 0;
  std::vector<Entry> entries_;
};

// The Home.xml of an open archive, with the same refusals for every command (no Home.xml, a
// serialized Home only).
std::string home_xml_of(const Archive& archive);

// A home as every command opens it: its archive (none for a bare Home.xml) and its Home.xml,
// under the same limits and checks, from a file or from bytes in memory (which must outlive it).
struct OpenedHome {
  std::optional<Archive> archive;
  std::string xml;
};
OpenedHome open_home_file(const std::string& path);
OpenedHome open_home_bytes(std::string_view bytes, const std::string& source);

// The first bytes of a file (at most `n`), for telling a home from JSON by its content; throws
// HomeError with the reason when it cannot be opened or is not a regular file.
std::string read_head(const std::string& path, std::size_t n);
// The whole of a bare Home.xml file, under the Home.xml cap.
std::string read_xml_file(const std::string& path);

}  // namespace sappo::sweethome::detail
