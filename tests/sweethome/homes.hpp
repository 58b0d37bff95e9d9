// Small Sweet Home 3D homes written by the tests themselves: Home.xml text, and .sh3d zips.
#pragma once

#include <zip.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sappo::test::sh3d {

// Coordinates in Sweet Home 3D's centimetres, y down the screen.
inline std::string points(const std::vector<std::pair<double, double>>& pts) {
  std::string s;
  for (const auto& [x, y] : pts) s += "<point x='" + std::to_string(x) + "' y='" + std::to_string(y) + "'/>";
  return s;
}

inline std::string rect(double x0, double y0, double x1, double y1) {
  return points({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

inline std::string room(const std::string& name, const std::string& pts, const std::string& attrs = "") {
  return "  <room" + (name.empty() ? std::string() : " name='" + name + "'") + " " + attrs + ">" + pts + "</room>\n";
}

inline std::string wall(const std::string& id, double x0, double y0, double x1, double y1, double thickness,
                        const std::string& attrs = "") {
  return "  <wall id='" + id + "' xStart='" + std::to_string(x0) + "' yStart='" + std::to_string(y0) + "' xEnd='" +
         std::to_string(x1) + "' yEnd='" + std::to_string(y1) + "' thickness='" + std::to_string(thickness) + "' " +
         attrs + "/>\n";
}

inline std::string piece(const std::string& name, double x, double y, double w, double d, double h,
                         const std::string& attrs = "", const std::string& element = "pieceOfFurniture") {
  return "  <" + element + " name='" + name + "' x='" + std::to_string(x) + "' y='" + std::to_string(y) + "' width='" +
         std::to_string(w) + "' depth='" + std::to_string(d) + "' height='" + std::to_string(h) + "' " + attrs + "/>\n";
}

inline std::string home(const std::string& body, const std::string& attrs = "") {
  return "<?xml version='1.0'?>\n<home version='7000' wallHeight='250.0' " + attrs + ">\n" + body + "</home>\n";
}

// Two rooms side by side, 3 × 3 m each, a 10 cm wall between them (x 300-310 cm).
inline std::string two_rooms(const std::string& extra = "") {
  return room("Left", rect(0, 0, 300, 300)) + room("Right", rect(310, 0, 610, 300)) + extra;
}

// A zip of (name, bytes) entries, in order.
inline std::string zip_of(const std::vector<std::pair<std::string, std::string>>& entries) {
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* buffer = zip_source_buffer_create(nullptr, 0, 0, &error);
  zip_source_keep(buffer);
  zip_t* za = zip_open_from_source(buffer, ZIP_TRUNCATE, &error);
  if (!za) throw std::runtime_error("zip_open_from_source");
  for (const auto& [name, data] : entries) {
    zip_source_t* s = zip_source_buffer(za, data.data(), data.size(), 0);
    if (zip_file_add(za, name.c_str(), s, ZIP_FL_ENC_UTF_8) < 0) throw std::runtime_error("zip_file_add");
  }
  if (zip_close(za) != 0) throw std::runtime_error("zip_close");
  zip_source_open(buffer);
  zip_source_seek(buffer, 0, SEEK_END);
  const zip_int64_t size = zip_source_tell(buffer);
  zip_source_seek(buffer, 0, SEEK_SET);
  std::string out(static_cast<std::size_t>(size), '\0');
  zip_source_read(buffer, out.data(), static_cast<zip_uint64_t>(size));
  zip_source_close(buffer);
  zip_source_free(buffer);
  return out;
}

// The entries of a zip, in order.
inline std::vector<std::pair<std::string, std::string>> unzip(const std::string& bytes) {
  zip_error_t error;
  zip_error_init(&error);
  zip_source_t* src = zip_source_buffer_create(bytes.data(), bytes.size(), 0, &error);
  zip_t* za = zip_open_from_source(src, ZIP_RDONLY, &error);
  if (!za) throw std::runtime_error("not a zip");
  std::vector<std::pair<std::string, std::string>> out;
  for (zip_int64_t i = 0; i < zip_get_num_entries(za, 0); ++i) {
    zip_stat_t st;
    zip_stat_index(za, static_cast<zip_uint64_t>(i), 0, &st);
    std::string data(static_cast<std::size_t>(st.size), '\0');
    zip_file_t* f = zip_fopen_index(za, static_cast<zip_uint64_t>(i), 0);
    zip_fread(f, data.data(), st.size);
    zip_fclose(f);
    out.emplace_back(st.name, std::move(data));
  }
  zip_discard(za);
  return out;
}

}  // namespace sappo::test::sh3d
