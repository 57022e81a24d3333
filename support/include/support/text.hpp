#pragma once

// Text helpers shared by the readers and the SVG/HTML writers. Internal.

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

namespace fuzzynav::support {

/// The UTF-8 encoding of U+FEFF, which some editors put at the start of a text file.
inline constexpr std::string_view k_utf8_bom = "\xEF\xBB\xBF";

/// `text` without a leading UTF-8 byte-order mark (unchanged when it has none).
std::string_view strip_utf8_bom(std::string_view text) noexcept;

/// `text` escaped for XML/HTML content and attribute values: & < > " ' become
/// &amp; &lt; &gt; &quot; &#39; (the last one valid in XML and in every HTML version).
/// Bytes are copied as they are otherwise: the caller passes valid UTF-8.
std::string xml_escape(std::string_view text);

/// `text` in single quotes for a message: control characters (below 0x20, and 0x7F) shown as
/// '?', and a text longer than `max_shown` bytes cut there and followed by "...".
std::string quote_for_message(std::string_view text, std::size_t max_shown);

/// `items` in order with `separator` between two of them ("a, b, c"; "" for none): the
/// lists of valid names in messages.
std::string join(std::span<const std::string> items, std::string_view separator = ", ");
std::string join(std::span<const std::string_view> items, std::string_view separator = ", ");

}  // namespace fuzzynav::support
