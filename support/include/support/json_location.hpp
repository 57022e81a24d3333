#pragma once

// Located JSON reading: the pieces every JSON loader of fuzzynav uses to name the place of
// an error (a JSON pointer, a line:column) and the value found there. Internal.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace fuzzynav::support {

namespace json_pointer {

/// One reference token of a JSON pointer (RFC 6901: `~` -> `~0`, `/` -> `~1`).
std::string token(std::string_view key);
/// The pointer of member `key` of the value at `pointer`.
std::string child(const std::string& pointer, std::string_view key);
/// The pointer of element `index` of the array at `pointer`.
std::string child(const std::string& pointer, std::size_t index);

}  // namespace json_pointer

/// "line:column" (1-based; columns count UTF-8 characters) of the character read last
/// when a parser stopped; `position` counts the bytes read, that one included (0: the start).
std::string line_column(std::string_view text, std::size_t position);

/// nlohmann's lexer takes a NUL byte for the end of the input and would silently ignore
/// whatever follows it; JSON text never contains one. The located message for the first
/// NUL of `text` ("L:C: malformed JSON: a NUL byte (JSON text cannot contain one)"), or
/// nothing when there is none.
std::optional<std::string> nul_byte_error(std::string_view text);

/// How `json_preview` bounds a rendering. The defaults are the rulebase loader's; the
/// scenario loader keeps its own (shorter) style so that its messages stay as they were.
struct PreviewStyle {
  std::size_t max_chars = 60;  ///< a longer rendering is cut...
  std::size_t cut_at = 60;     ///< ...after this many characters, then "..." is appended
  int max_depth = 3;           ///< containers nested deeper show as [...] / {...}
};

/// A bounded rendering of `value` for messages: compact JSON, cut after about
/// `style.cut_at` characters (never inside a UTF-8 sequence) and below `style.max_depth`
/// levels of nesting, with "..." where something was left out. Never a full dump (which
/// recurses once per level of a deeply nested value); strings that are not UTF-8 get U+FFFD.
std::string json_preview(const nlohmann::ordered_json& value, const PreviewStyle& style = {});

}  // namespace fuzzynav::support
