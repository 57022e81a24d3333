#include <support/text.hpp>

#include <cstddef>

namespace fuzzynav::support {
namespace {

template <typename Items>
std::string join_items(const Items& items, std::string_view separator) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += separator;
    out += items[i];
  }
  return out;
}

}  // namespace

std::string quote_for_message(std::string_view text, std::size_t max_shown) {
  std::string out = "'";
  for (const char ch : text.substr(0, max_shown)) {
    const auto c = static_cast<unsigned char>(ch);
    out += (c < 0x20 || c == 0x7F) ? '?' : ch;
  }
  if (text.size() > max_shown) out += "...";
  return out + "'";
}

std::string join(std::span<const std::string> items, std::string_view separator) {
  return join_items(items, separator);
}

std::string join(std::span<const std::string_view> items, std::string_view separator) {
  return join_items(items, separator);
}

std::string_view strip_utf8_bom(std::string_view text) noexcept {
  if (text.starts_with(k_utf8_bom)) text.remove_prefix(k_utf8_bom.size());
  return text;
}

std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size() + 8);
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace fuzzynav::support
