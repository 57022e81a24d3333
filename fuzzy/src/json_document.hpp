#pragma once

// The JSON document under the rulebase format (json_read.cpp, json_write.cpp): the
// parser, which keeps members in file order, rejects duplicate keys and locates syntax
// errors, and the message helpers the reader and the writer share. Internal.

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace fuzzy::detail {

/// The document of the format: objects keep their members in file order.
using Json = nlohmann::ordered_json;

/// A message safe to print and to hand to Python: control characters and
/// bytes that are not UTF-8 become '?'.
std::string printable(std::string_view text);

/// A name from the file, quoted for a message ('centriod'); very long names are cut.
std::string quote(std::string_view name);

/// Parses a JSON text into a document.
/// @throws Error on a NUL byte, "line:column: malformed JSON: ..." on a syntax error,
///         or "<pointer>: duplicate key 'k'" on a key given twice in one object.
Json parse_document(std::string_view text);

}  // namespace fuzzy::detail
