#pragma once
// A JSON string literal from any text: the one escaper every report, log and schema writer of
// the tree uses (match and experiment reports, the replay page, the dataset's files, the
// simulator's result), so all of them read back with any JSON parser.
#include <cstdint>
#include <string>
#include <string_view>

#include <fullback/sdk/export.h>

namespace fullback {

/// Where the literal goes. ForHtmlScript also escapes '<', so the text can never close the
/// <script> element of a page it is embedded in.
enum class JsonEscape : std::uint8_t { Plain, ForHtmlScript };

/// Appends `text` as a JSON string literal, quotes included: '"' and '\' backslashed, newline
/// and tab as \n and \t, every other control character as \u00XX. Bytes >= 0x80 pass as they
/// are (UTF-8 stays UTF-8).
FULLBACK_SDK_API void append_json_string(std::string& out, std::string_view text,
                                         JsonEscape escape = JsonEscape::Plain);

/// The same as a new string.
FULLBACK_SDK_API std::string json_string(std::string_view text, JsonEscape escape = JsonEscape::Plain);

}  // namespace fullback
