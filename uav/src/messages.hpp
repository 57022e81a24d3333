#pragma once

// How the uav module's messages print numbers: the shortest text that reads back as the same
// double (fuzzy::format_number), so that an error shows the number written in the file, not
// a 6-digit rounding of it. Internal.

#include <string>
#include <string_view>

#include <fuzzy/term.hpp>
#include <uav/error.hpp>
#include <uav/geometry.hpp>

namespace uav::detail {

/// `v` in the shortest round-trip form ("0.1", "1e+300", "nan", "-inf").
inline std::string number_text(double v) { return fuzzy::format_number(v); }

/// `p` as "[x, y]", each coordinate as number_text writes it.
inline std::string point_text(const Vec2& p) {
  return "[" + number_text(p.x()) + ", " + number_text(p.y()) + "]";
}

/// Throws Error "where: what, got value".
[[noreturn]] inline void fail_value(std::string_view where, std::string_view what, double value) {
  throw Error(std::string(where) + ": " + std::string(what) + ", got " + number_text(value));
}

}  // namespace uav::detail
