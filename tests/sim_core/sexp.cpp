#include "sexp.h"

#include <stdexcept>

namespace fullback::sim::test {
namespace {

Sexp parse_one(std::string_view s, std::size_t& i) {
  Sexp out;
  while (i < s.size() && s[i] == ' ') ++i;
  if (i >= s.size()) throw std::runtime_error("sexp: unexpected end");
  if (s[i] == '(') {
    out.is_list = true;
    ++i;
    while (true) {
      while (i < s.size() && s[i] == ' ') ++i;
      if (i >= s.size()) throw std::runtime_error("sexp: missing )");
      if (s[i] == ')') {
        ++i;
        break;
      }
      out.items.push_back(parse_one(s, i));
    }
    return out;
  }
  const std::size_t start = i;
  while (i < s.size() && s[i] != ' ' && s[i] != '(' && s[i] != ')') ++i;
  out.atom = std::string(s.substr(start, i - start));
  return out;
}

}  // namespace

std::vector<Sexp> parse_sexps(std::string_view text) {
  std::vector<Sexp> out;
  std::size_t i = 0;
  while (true) {
    while (i < text.size() && text[i] == ' ') ++i;
    if (i >= text.size()) break;
    out.push_back(parse_one(text, i));
  }
  return out;
}

}  // namespace fullback::sim::test
