#pragma once
// Test helpers: read recorded transcripts and compare S-expression shapes (names kept,
// numbers -> N, quoted strings -> S).
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace fullback::sim::server::testing {

struct TranscriptLine {
  bool sent = false;       ///< client -> server
  std::string text;
};

inline std::vector<TranscriptLine> read_transcript(const std::string& name) {
  std::ifstream f(std::string(FULLBACK_SIM_SERVER_DATA_DIR) + "/" + name);
  std::vector<TranscriptLine> out;
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind("send ", 0) == 0) out.push_back({true, line.substr(5)});
    else if (line.rfind("recv ", 0) == 0) out.push_back({false, line.substr(5)});
  }
  return out;
}

inline std::vector<std::string> received(const std::string& name, std::string_view prefix) {
  std::vector<std::string> out;
  for (auto& l : read_transcript(name))
    if (!l.sent && l.text.rfind(prefix, 0) == 0) out.push_back(l.text);
  return out;
}

inline bool is_number(std::string_view w) {
  if (w.empty()) return false;
  std::size_t i = (w[0] == '-' || w[0] == '+') ? 1 : 0;
  bool digit = false;
  for (; i < w.size(); ++i) {
    const char c = w[i];
    if (c >= '0' && c <= '9') digit = true;
    else if (c == '.' || c == 'e' || c == 'E' || c == '-' || c == '+') continue;
    else return false;
  }
  return digit;
}

/// Shape of an S-expression: words kept, numbers N, quoted strings S, single spaces.
inline std::string shape(std::string_view s) {
  std::string out;
  std::size_t i = 0;
  auto sep = [&out]() { if (!out.empty() && out.back() != '(') out.push_back(' '); };
  while (i < s.size()) {
    const char c = s[i];
    if (c == ' ' || c == '\n' || c == '\t' || c == '\0') { ++i; continue; }
    if (c == '(') { sep(); out.push_back('('); ++i; continue; }
    if (c == ')') { out.push_back(')'); ++i; continue; }
    if (c == '"') {
      const auto e = s.find('"', i + 1);
      sep();
      out += "S";
      i = e == std::string_view::npos ? s.size() : e + 1;
      continue;
    }
    const std::size_t b = i;
    while (i < s.size() && s[i] != ' ' && s[i] != '(' && s[i] != ')' && s[i] != '"' && s[i] != '\0') ++i;
    sep();
    const auto w = s.substr(b, i - b);
    out += is_number(w) ? std::string("N") : std::string(w);
  }
  return out;
}

/// The depth-1 items of a message "(head a (b) (c d))" -> "a", "(b)", "(c d)".
inline std::vector<std::string> top_level_items(std::string_view s) {
  std::vector<std::string> out;
  int depth = 0;
  std::size_t start = std::string_view::npos;
  bool in_quote = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '"') in_quote = !in_quote;
    if (in_quote) continue;
    if (c == '(') {
      ++depth;
      if (depth == 2) start = i;
    } else if (c == ')') {
      if (depth == 2 && start != std::string_view::npos) {
        out.emplace_back(s.substr(start, i + 1 - start));
        start = std::string_view::npos;
      }
      --depth;
    }
  }
  return out;
}

}  // namespace fullback::sim::server::testing
