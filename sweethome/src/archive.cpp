#include "archive.hpp"

#include <zip.h>

#include <memory>
#include <stdexcept>

#include "model.hpp"
#include "sappo/geometry/io.hpp"

namespace sappo::sweethome::detail {
std::string read_bytes(const std::string& path) {
  auto text = geometry::read_text_file(path);
  if (!text) throw HomeError({path, "file", "cannot be read"});
  return *text;
}

std::vector<ZipEntry> read_zip(const std::string& bytes, const std::string& source) {
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* src = zip_source_buffer_create(bytes.data(), bytes.size(), 0, &error);
  if (!src) throw HomeError({source, "zip", "cannot be opened: " + std::string(zip_error_strerror(&error))});
  // ZIP_CHECKCONS: a truncated or damaged archive is refused here, not half read.
  zip_t* za = zip_open_from_source(src, ZIP_RDONLY | ZIP_CHECKCONS, &error);
  if (!za) {
    const std::string why = zip_error_strerror(&error);
    zip_source_free(src);
    zip_error_fini(&error);
    throw HomeError({source, "zip", "corrupt zip archive (" + why + ")"});
  }
  std::unique_ptr<zip_t, decltype(&zip_discard)> archive(za, &zip_discard);
  std::vector<ZipEntry> out;
  const zip_int64_t count = zip_get_num_entries(za, 0);
  for (zip_int64_t i = 0; i < count; ++i) {
    zip_stat_t st;
    zip_stat_init(&st);
    if (zip_stat_index(za, static_cast<zip_uint64_t>(i), 0, &st) != 0) {
      throw HomeError({source, "zip entry " + std::to_string(i), "corrupt zip archive (" + std::string(zip_strerror(za)) + ")"});
    }
    ZipEntry e;
    e.name = st.name;
    e.compressed = (st.valid & ZIP_STAT_COMP_METHOD) ? st.comp_method != ZIP_CM_STORE : true;
    e.mtime = (st.valid & ZIP_STAT_MTIME) ? st.mtime : 0;
    zip_file_t* f = zip_fopen_index(za, static_cast<zip_uint64_t>(i), 0);
    if (!f) throw HomeError({source, "zip entry '" + e.name + "'", "corrupt zip archive (" + std::string(zip_strerror(za)) + ")"});
    e.data.resize(static_cast<std::size_t>(st.size));
    const zip_int64_t got = zip_fread(f, e.data.data(), st.size);
    const std::string why = got < 0 ? zip_file_strerror(f) : "";
    zip_fclose(f);
    if (got < 0 || static_cast<zip_uint64_t>(got) != st.size) {
      throw HomeError({source, "zip entry '" + e.name + "'", "corrupt zip archive (" + (why.empty() ? "short read" : why) + ")"});
    }
    out.push_back(std::move(e));
  }
  return out;
}

std::string write_zip(const std::vector<ZipEntry>& entries) {
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* buffer = zip_source_buffer_create(nullptr, 0, 0, &error);
  if (!buffer) throw std::runtime_error("libzip: " + std::string(zip_error_strerror(&error)));
  zip_source_keep(buffer);  // the archive's bytes are read back from it after zip_close
  std::unique_ptr<zip_source_t, decltype(&zip_source_free)> keep(buffer, &zip_source_free);
  zip_t* za = zip_open_from_source(buffer, ZIP_TRUNCATE, &error);
  if (!za) throw std::runtime_error("libzip: " + std::string(zip_error_strerror(&error)));
  for (const auto& e : entries) {
    zip_source_t* data = zip_source_buffer(za, e.data.data(), e.data.size(), 0);
    const zip_int64_t index = data ? zip_file_add(za, e.name.c_str(), data, ZIP_FL_ENC_UTF_8) : -1;
    if (index < 0) {
      if (data) zip_source_free(data);
      const std::string why = zip_strerror(za);
      zip_discard(za);
      throw std::runtime_error("libzip: cannot add " + e.name + ": " + why);
    }
    const auto i = static_cast<zip_uint64_t>(index);
    zip_set_file_compression(za, i, e.compressed ? ZIP_CM_DEFLATE : ZIP_CM_STORE, 0);
    if (e.mtime != 0) zip_file_set_mtime(za, i, e.mtime, 0);
  }
  if (zip_close(za) != 0) {
    const std::string why = zip_strerror(za);
    zip_discard(za);
    throw std::runtime_error("libzip: " + why);
  }
  std::string out;
  if (zip_source_open(buffer) != 0) throw std::runtime_error("libzip: cannot read the archive back");
  zip_source_seek(buffer, 0, SEEK_END);
  const zip_int64_t size = zip_source_tell(buffer);
  zip_source_seek(buffer, 0, SEEK_SET);
  out.resize(static_cast<std::size_t>(size));
  const zip_int64_t got = zip_source_read(buffer, out.data(), static_cast<zip_uint64_t>(size));
  zip_source_close(buffer);
  if (got != size) throw std::runtime_error("libzip: short read of the archive");
  return out;
}

std::string read_home_xml(const std::string& path) {
  std::string bytes = read_bytes(path);
  if (!is_zip(bytes)) return bytes;
  const auto entries = read_zip(bytes, path);
  bool serialized = false;
  for (const auto& e : entries) {
    if (e.name == "Home.xml") return e.data;
    serialized = serialized || e.name == "Home";
  }
  if (serialized) {
    throw HomeError({path, "zip", "holds no Home.xml, only a serialized 'Home' entry (saved by Sweet Home 3D "
                                  "before version 5.3): open it and save it again with Sweet Home 3D 5.3 or later"});
  }
  throw HomeError({path, "zip", "holds no Home.xml entry: not a Sweet Home 3D home"});
}

}  // namespace sappo::sweethome::detail
