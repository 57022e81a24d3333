#pragma once
// Text and number helpers shared by the report's writers (report_figure.cpp, report_html.cpp,
// report_export.cpp). Internal to fuzzynav_uav.

#include <charconv>
#include <cstddef>
#include <string>
#include <string_view>

namespace uav::detail {

/// `s` with invalid UTF-8 bytes replaced by '?' and control characters (which XML 1.0 forbids)
/// by spaces.
std::string sanitize_utf8(std::string_view s);

/// Escaped for XML/HTML text and attribute values (after sanitize_utf8).
std::string escape(std::string_view raw);

/// Number of code points (for text width estimates).
std::size_t utf8_length(std::string_view s);

/// std::to_chars of `v` in `fmt` with `precision`, as a string.
std::string to_chars_string(double v, std::chars_format fmt, int precision);

/// A number for people to read: fixed `decimals`, "n/a" when not finite.
std::string readable(double v, int decimals = 2);

}  // namespace uav::detail
