// Zip archives written byte by byte, so that a test can make the ones libzip never would: sizes
// and CRCs that lie, an entry of a gigabyte of zeros deflated without holding it in memory. Only
// what a .sh3d needs: stored or deflated entries, no zip64, no data descriptors.
#pragma once

#include <zlib.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sappo::test::craft {

struct Entry {
  std::string name;
  std::string data;          // the bytes as stored in the archive (deflated or not)
  std::uint16_t method = 8;  // 0 stored, 8 deflated
  std::uint32_t crc = 0;     // as the headers state it
  std::uint32_t size = 0;    // uncompressed, as the headers state it
};

// Raw deflate (no zlib header), fed in chunks by `next` until it returns an empty view; the
// CRC and the length of what was fed come back in crc and size.
template <class Next>
std::string deflate_stream(Next next, std::uint32_t& crc, std::uint64_t& size) {
  z_stream z{};
  if (deflateInit2(&z, 1, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) throw std::runtime_error("deflateInit2");
  std::string out;
  char buffer[1 << 16];
  crc = static_cast<std::uint32_t>(crc32(0L, Z_NULL, 0));
  size = 0;
  for (bool more = true; more;) {
    std::string_view in = next();
    more = !in.empty();
    // Not with an empty chunk: crc32 given a null buffer returns the initial value, not crc.
    if (more)
      crc = static_cast<std::uint32_t>(
          crc32(crc, reinterpret_cast<const Bytef*>(in.data()), static_cast<uInt>(in.size())));
    size += in.size();
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
    z.avail_in = static_cast<uInt>(in.size());
    do {
      z.next_out = reinterpret_cast<Bytef*>(buffer);
      z.avail_out = sizeof buffer;
      deflate(&z, more ? Z_NO_FLUSH : Z_FINISH);
      out.append(buffer, sizeof buffer - z.avail_out);
    } while (z.avail_out == 0);
  }
  deflateEnd(&z);
  return out;
}

inline Entry deflated(std::string name, std::string_view data) {
  Entry e;
  e.name = std::move(name);
  bool given = false;
  std::uint64_t size = 0;
  e.data = deflate_stream(
      [&]() -> std::string_view {
        if (given) return {};
        given = true;
        return data;
      },
      e.crc, size);
  e.size = static_cast<std::uint32_t>(size);
  return e;
}

inline Entry stored(std::string name, std::string data) {
  Entry e;
  e.name = std::move(name);
  e.method = 0;
  e.crc = static_cast<std::uint32_t>(
      crc32(0L, reinterpret_cast<const Bytef*>(data.data()), static_cast<uInt>(data.size())));
  e.size = static_cast<std::uint32_t>(data.size());
  e.data = std::move(data);
  return e;
}

// `bytes` of `fill`, deflated a megabyte at a time: a gigabyte costs a few megabytes.
inline Entry deflated_fill(std::string name, std::uint64_t bytes, char fill) {
  Entry e;
  e.name = std::move(name);
  const std::string chunk(1 << 20, fill);
  std::uint64_t left = bytes, size = 0;
  e.data = deflate_stream(
      [&]() -> std::string_view {
        const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(left, chunk.size()));
        left -= n;
        return std::string_view(chunk.data(), n);
      },
      e.crc, size);
  e.size = static_cast<std::uint32_t>(size);
  return e;
}

inline void put16(std::string& s, std::uint32_t v) {
  s += static_cast<char>(v & 0xff);
  s += static_cast<char>((v >> 8) & 0xff);
}
inline void put32(std::string& s, std::uint32_t v) {
  put16(s, v & 0xffff);
  put16(s, v >> 16);
}

// The archive: local headers and data, the central directory, its end record.
inline std::string zip(const std::vector<Entry>& entries) {
  std::string out, central;
  for (const auto& e : entries) {
    const auto offset = static_cast<std::uint32_t>(out.size());
    auto header = [&](std::string& s, bool in_central) {
      put32(s, in_central ? 0x02014b50 : 0x04034b50);
      if (in_central) put16(s, 20);  // made by
      put16(s, 20);                  // needed to extract
      put16(s, 0x0800);              // UTF-8 names
      put16(s, e.method);
      put16(s, 0);       // time
      put16(s, 0x5a21);  // date: 2025-01-01
      put32(s, e.crc);
      put32(s, static_cast<std::uint32_t>(e.data.size()));
      put32(s, e.size);
      put16(s, static_cast<std::uint32_t>(e.name.size()));
      put16(s, 0);  // extra
      if (in_central) {
        put16(s, 0);  // comment
        put16(s, 0);  // disk
        put16(s, 0);  // internal attributes
        put32(s, 0);  // external attributes
        put32(s, offset);
      }
      s += e.name;
    };
    header(out, false);
    out += e.data;
    header(central, true);
  }
  const auto start = static_cast<std::uint32_t>(out.size());
  out += central;
  put32(out, 0x06054b50);
  put16(out, 0);
  put16(out, 0);
  put16(out, static_cast<std::uint32_t>(entries.size()));
  put16(out, static_cast<std::uint32_t>(entries.size()));
  put32(out, static_cast<std::uint32_t>(central.size()));
  put32(out, start);
  put16(out, 0);
  return out;
}

}  // namespace sappo::test::craft
