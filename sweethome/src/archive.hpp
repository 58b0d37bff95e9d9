// Zip archives through libzip (internal header): a .sh3d is a zip whose `Home.xml` entry
// describes the home and whose other entries hold its models, textures and icons.
#pragma once

#include <ctime>
#include <string>
#include <string_view>
#include <vector>

namespace sappo::sweethome::detail {

struct ZipEntry {
  std::string name;
  std::string data;
  bool compressed = true;  // deflated rather than stored
  std::time_t mtime = 0;
};

inline bool is_zip(std::string_view bytes) { return bytes.size() >= 4 && bytes.substr(0, 4) == "PK\x03\x04"; }

// Every entry in archive order; a corrupt archive throws HomeError naming `source`.
std::vector<ZipEntry> read_zip(const std::string& bytes, const std::string& source);
// The archive holding these entries in this order.
std::string write_zip(const std::vector<ZipEntry>& entries);

// The bytes of a file; throws HomeError when it cannot be read.
std::string read_bytes(const std::string& path);

}  // namespace sappo::sweethome::detail
