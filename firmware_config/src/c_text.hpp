// Writing C source text that avr-gcc (C and C++) and arm-none-eabi-g++ accept alike.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace sappo::firmware_config::detail {

// "text" as a C string literal: quotes, backslashes and every byte outside printable ASCII
// escaped (octal, so that a following digit cannot extend the escape).
std::string c_string(std::string_view text);

// Text safe inside a /* */ comment: control bytes escaped, "*/" broken up.
std::string c_comment_text(std::string_view text);

// Integer literals with the suffix their type needs where int is 16 bits (AVR): usable in
// #if as well as in code, without INT32_C (avr-libc hides it from C++).
std::string c_int32(std::int64_t v);    // 7500L, (-5L), (-2147483647L - 1)
std::string c_uint32(std::uint64_t v);  // 30445UL
std::string c_uint16(std::uint64_t v);  // 9000U
std::string c_int16(std::int64_t v);    // 1700, (-4500)
std::string c_hex8(std::uint8_t v);     // 0x3C

// Lines of "#define NAME value  /* comment */" with the values aligned.
class DefineBlock {
 public:
  void add(std::string name, std::string value, std::string comment = "");
  std::string str() const;

 private:
  struct Line {
    std::string name, value, comment;
  };
  std::vector<Line> lines_;
};

// "{a, b, c}" wrapped to lines of at most `width` characters, each continuation indented.
std::string c_initializer(const std::vector<std::string>& items, std::size_t indent, std::size_t width = 96);

}  // namespace sappo::firmware_config::detail
