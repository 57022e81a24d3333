// The JSON document under the rulebase format: parsing with located errors and the
// shared message helpers (json_document.hpp).

#include "json_document.hpp"

#include <cstddef>
#include <iterator>
#include <string>
#include <string_view>
#include <unordered_set>
#include <utility>
#include <vector>

#include <support/json_location.hpp>

#include <fuzzy/error.hpp>

namespace fuzzy::detail {
namespace {

using fuzzynav::support::json_pointer::child;

/// Length of the valid UTF-8 sequence starting at text[i], or 0.
std::size_t utf8_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  std::size_t n = 0;
  if (lead < 0x80U) return 1;
  if (lead >= 0xC2U && lead <= 0xDFU) n = 2;
  if (lead >= 0xE0U && lead <= 0xEFU) n = 3;
  if (lead >= 0xF0U && lead <= 0xF4U) n = 4;
  if (n == 0 || i + n > text.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0U) != 0x80U) return 0;
  }
  return n;
}

}  // namespace

std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = utf8_length(text, i);
    const auto c = static_cast<unsigned char>(text[i]);
    if (n == 0 || (n == 1 && (c < 0x20U || c == 0x7FU))) {
      out += '?';
      ++i;
    } else {
      out.append(text.substr(i, n));
      i += n;
    }
  }
  return out;
}

std::string quote(std::string_view name) {
  constexpr std::size_t k_max_shown = 60;
  if (name.size() <= k_max_shown) return "'" + std::string(name) + "'";
  std::size_t cut = k_max_shown;
  while (cut > 0 && (static_cast<unsigned char>(name[cut]) & 0xC0U) == 0x80U) --cut;
  return "'" + std::string(name.substr(0, cut)) + "...'";
}

namespace {

// Parsing: a SAX handler that builds the document, rejects duplicate keys and
// keeps the position of a syntax error.

class DocumentBuilder {
 public:
  using number_integer_t = Json::number_integer_t;
  using number_unsigned_t = Json::number_unsigned_t;
  using number_float_t = Json::number_float_t;
  using string_t = Json::string_t;
  using binary_t = Json::binary_t;

  bool null() { return add(Json(nullptr)) != nullptr; }
  bool boolean(bool value) { return add(Json(value)) != nullptr; }
  bool number_integer(number_integer_t value) { return add(Json(value)) != nullptr; }
  bool number_unsigned(number_unsigned_t value) { return add(Json(value)) != nullptr; }
  bool number_float(number_float_t value, const string_t& /*text*/) {
    return add(Json(value)) != nullptr;
  }
  bool string(string_t& value) { return add(Json(std::move(value))) != nullptr; }
  bool binary(binary_t& value) { return add(Json::binary(std::move(value))) != nullptr; }

  bool start_object(std::size_t /*elements*/) {
    Json* object = add(Json::object());
    stack_.push_back({object, {}});
    return true;
  }
  bool end_object() {
    stack_.pop_back();
    return true;
  }
  bool start_array(std::size_t /*elements*/) {
    Json* array = add(Json::array());
    stack_.push_back({array, {}});
    return true;
  }
  bool end_array() {
    stack_.pop_back();
    return true;
  }

  bool key(string_t& name) {
    // A set per object: ordered_json looks keys up linearly.
    if (!stack_.back().keys.insert(name).second) {
      duplicate_ = child(open_pointer(), name) + ": duplicate key " + quote(name);
      return false;
    }
    key_ = std::move(name);
    return true;
  }

  bool parse_error(std::size_t position, const std::string& /*last_token*/,
                   const Json::exception& error) {
    syntax_error_ = true;
    position_ = position;
    // "[json.exception.parse_error.101] parse error at line 1, column 2: what" -> "what".
    std::string_view what = error.what();
    if (const auto end = what.find("] ");
        what.starts_with("[json.exception.") && end != std::string_view::npos) {
      what.remove_prefix(end + 2);
    }
    if (what.starts_with("parse error")) {
      if (const auto colon = what.find(": "); colon != std::string_view::npos) {
        what.remove_prefix(colon + 2);
      }
    }
    syntax_message_ = std::string(what);
    return false;
  }

  Json& document() { return root_; }
  bool syntax_error() const { return syntax_error_; }
  std::size_t position() const { return position_; }
  const std::string& syntax_message() const { return syntax_message_; }
  const std::string& duplicate_message() const { return duplicate_; }

 private:
  // Puts a value where the document is being built; returns where it went.
  Json* add(Json value) {
    if (stack_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    Json& parent = *stack_.back().container;
    if (parent.is_array()) {
      parent.push_back(std::move(value));
      return &parent.back();
    }
    // The key is new (checked in key()): append without ordered_map's linear search.
    auto& members = static_cast<Json::object_t::Container&>(parent.get_ref<Json::object_t&>());
    members.emplace_back(std::move(key_), std::move(value));
    return &members.back().second;
  }

  // The pointer of the innermost open container.
  std::string open_pointer() const {
    std::string pointer;
    for (std::size_t i = 0; i + 1 < stack_.size(); ++i) {
      const Json& container = *stack_[i].container;
      if (container.is_array()) {
        pointer = child(pointer, container.size() - 1);
      } else {
        pointer = child(pointer, std::prev(container.end()).key());
      }
    }
    return pointer;
  }

  struct Open {
    Json* container;
    std::unordered_set<std::string> keys;  // objects only
  };

  Json root_;
  std::vector<Open> stack_;
  std::string key_;
  bool syntax_error_ = false;
  std::size_t position_ = 0;
  std::string syntax_message_;
  std::string duplicate_;
};

}  // namespace

using fuzzynav::support::line_column;

Json parse_document(std::string_view text) {
  if (const auto nul = fuzzynav::support::nul_byte_error(text)) throw Error(*nul);
  DocumentBuilder builder;
  if (Json::sax_parse(text.begin(), text.end(), &builder)) return std::move(builder.document());
  if (builder.syntax_error()) {
    throw Error(line_column(text, builder.position()) +
                ": malformed JSON: " + printable(builder.syntax_message()));
  }
  throw Error(printable(builder.duplicate_message()));
}

}  // namespace fuzzy::detail
