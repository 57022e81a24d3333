// Text and number helpers shared by the report's writers.
#include "report_text.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <support/text.hpp>

namespace uav::detail {

std::string sanitize_utf8(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      out += (c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f ? ' ' : s[i];
      ++i;
      continue;
    }
    std::size_t len = 0;
    unsigned min = 0;
    if ((c & 0xe0) == 0xc0) {
      len = 2;
      min = 0x80;
    } else if ((c & 0xf0) == 0xe0) {
      len = 3;
      min = 0x800;
    } else if ((c & 0xf8) == 0xf0) {
      len = 4;
      min = 0x10000;
    }
    bool ok = len > 0 && i + len <= s.size();
    unsigned cp = len == 2 ? (c & 0x1fu) : len == 3 ? (c & 0x0fu) : (c & 0x07u);
    for (std::size_t k = 1; ok && k < len; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + k]);
      ok = (cc & 0xc0) == 0x80;
      cp = (cp << 6) | (cc & 0x3fu);
    }
    ok = ok && cp >= min && cp <= 0x10ffff && !(cp >= 0xd800 && cp <= 0xdfff) && cp != 0xfffe &&
         cp != 0xffff;
    if (ok) {
      out.append(s.substr(i, len));
      i += len;
    } else {
      out += '?';
      ++i;
    }
  }
  return out;
}

std::string escape(std::string_view raw) {
  return fuzzynav::support::xml_escape(sanitize_utf8(raw));
}

std::size_t utf8_length(std::string_view s) {
  return static_cast<std::size_t>(std::count_if(
      s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xc0) != 0x80; }));
}

std::string to_chars_string(double v, std::chars_format fmt, int precision) {
  std::array<char, 64> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v, fmt, precision);
  return std::string(buf.data(), r.ptr);
}

std::string readable(double v, int decimals) {
  if (!std::isfinite(v)) return "n/a";
  if (std::abs(v) >= 1e9) return to_chars_string(v, std::chars_format::general, 4);
  std::string s = to_chars_string(v, std::chars_format::fixed, decimals);
  if (s.find_first_not_of("-0.") == std::string::npos) s = decimals > 0 ? "0." : "0";
  if (s == "0.") s += std::string(static_cast<std::size_t>(decimals), '0');
  return s;
}

}  // namespace uav::detail
