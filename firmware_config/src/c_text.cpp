#include "c_text.hpp"

#include <algorithm>
#include <cstdio>

namespace sappo::firmware_config::detail {

std::string c_string(std::string_view text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c >= 0x20 && c < 0x7F && c != '?') {  // '?' would allow trigraphs
      out += static_cast<char>(c);
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\%03o", c);
      out += buf;
    }
  }
  return out + "\"";
}

std::string c_comment_text(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7F) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", c);
      out += buf;
    } else if (c == '*' && i + 1 < text.size() && text[i + 1] == '/') {
      out += "* ";
    } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '*') {
      out += "/ ";
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

// snprintf rather than "(" + std::to_string(): GCC 12 warns falsely (-Wrestrict) on the latter.
std::string c_int32(std::int64_t v) {
  if (v == -2147483648LL) return "(-2147483647L - 1)";
  char buf[32];
  std::snprintf(buf, sizeof buf, v < 0 ? "(%lldL)" : "%lldL", static_cast<long long>(v));
  return buf;
}
std::string c_uint32(std::uint64_t v) { return std::to_string(v) + "UL"; }
std::string c_uint16(std::uint64_t v) { return std::to_string(v) + "U"; }
std::string c_int16(std::int64_t v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, v < 0 ? "(%lld)" : "%lld", static_cast<long long>(v));
  return buf;
}
std::string c_hex8(std::uint8_t v) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", v);
  return buf;
}

void DefineBlock::add(std::string name, std::string value, std::string comment) {
  lines_.push_back({std::move(name), std::move(value), std::move(comment)});
}

std::string DefineBlock::str() const {
  std::size_t name_w = 0, value_w = 0;
  for (const auto& l : lines_) {
    name_w = std::max(name_w, l.name.size());
    value_w = std::max(value_w, l.value.size());
  }
  std::string out;
  for (const auto& l : lines_) {
    std::string line = "#define " + l.name + std::string(name_w - l.name.size() + 1, ' ') + l.value;
    if (!l.comment.empty()) {
      line += std::string(value_w - l.value.size() + 2, ' ') + "/* " + c_comment_text(l.comment) + " */";
    }
    out += line + "\n";
  }
  return out;
}

std::string c_initializer(const std::vector<std::string>& items, std::size_t indent, std::size_t width) {
  std::string out = "{";
  std::size_t column = indent + 1;
  for (std::size_t i = 0; i < items.size(); ++i) {
    std::string item = items[i] + (i + 1 < items.size() ? "," : "");
    if (i > 0 && column + 1 + item.size() > width) {
      out += '\n';
      out.append(indent + 1, ' ');
      column = indent + 1;
    } else if (i > 0) {
      out += " ";
      ++column;
    }
    out += item;
    column += item.size();
  }
  return out + "}";
}

}  // namespace sappo::firmware_config::detail
