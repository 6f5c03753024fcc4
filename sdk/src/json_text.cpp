#include <fullback/sdk/json_text.h>

namespace fullback {

void append_json_string(std::string& out, std::string_view text, JsonEscape escape) {
  static constexpr char kHex[] = "0123456789abcdef";
  out += '"';
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || (c == '<' && escape == JsonEscape::ForHtmlScript)) {
      out += "\\u00";
      out += kHex[u >> 4];
      out += kHex[u & 0xf];
    } else {
      out += c;
    }
  }
  out += '"';
}

std::string json_string(std::string_view text, JsonEscape escape) {
  std::string out;
  out.reserve(text.size() + 2);
  append_json_string(out, text, escape);
  return out;
}

}  // namespace fullback
