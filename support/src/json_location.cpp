#include <support/json_location.hpp>

#include <algorithm>

namespace fuzzynav::support {

namespace json_pointer {

std::string token(std::string_view key) {
  std::string out;
  out.reserve(key.size());
  for (const char c : key) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

std::string child(const std::string& pointer, std::string_view key) {
  return pointer + "/" + token(key);
}

std::string child(const std::string& pointer, std::size_t index) {
  return pointer + "/" + std::to_string(index);
}

}  // namespace json_pointer

std::string line_column(std::string_view text, std::size_t position) {
  const std::size_t index = std::min(position == 0 ? 0 : position - 1, text.size());
  std::size_t line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < index; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  std::size_t column = 1;
  for (std::size_t i = line_start; i < index; ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0U) != 0x80U) ++column;
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

std::optional<std::string> nul_byte_error(std::string_view text) {
  const std::size_t nul = text.find('\0');
  if (nul == std::string_view::npos) return std::nullopt;
  return line_column(text, nul + 1) + ": malformed JSON: a NUL byte (JSON text cannot contain one)";
}

namespace {

using Json = nlohmann::ordered_json;

std::string dump_scalar(const Json& value) {
  return value.dump(-1, ' ', false, Json::error_handler_t::replace);
}

void preview_into(std::string& out, const Json& value, int depth, const PreviewStyle& style) {
  if (out.size() > style.max_chars) return;
  if (value.is_array() || value.is_object()) {
    const bool object = value.is_object();
    out += object ? '{' : '[';
    if (depth >= style.max_depth && !value.empty()) {
      out += "...";
    } else {
      bool first = true;
      for (auto it = value.begin(); it != value.end() && out.size() <= style.max_chars; ++it) {
        if (!first) out += ", ";
        first = false;
        if (object) out += dump_scalar(Json(it.key())) + ": ";
        preview_into(out, *it, depth + 1, style);
      }
    }
    out += object ? '}' : ']';
  } else {
    out += dump_scalar(value);
  }
}

}  // namespace

std::string json_preview(const Json& value, const PreviewStyle& style) {
  std::string out;
  preview_into(out, value, 0, style);
  if (out.size() > style.max_chars) {
    std::size_t cut = std::min(style.cut_at, out.size());
    // Never cut inside a UTF-8 sequence.
    while (cut > 0 && (static_cast<unsigned char>(out[cut]) & 0xC0U) == 0x80U) --cut;
    out.resize(cut);
    out += "...";
  }
  return out;
}

}  // namespace fuzzynav::support
