#pragma once
// Minimal s-expression reader for the command strings recorded in the fixtures, e.g.
// "(turn 90)(dash 100)" or "(move (player PhysL 1) 0 0 0 0 0)".
#include <string>
#include <string_view>
#include <vector>

namespace fullback::sim::test {

struct Sexp {
  std::string atom;           ///< set for atoms
  std::vector<Sexp> items;    ///< set for lists
  bool is_list = false;

  double num(std::size_t i) const { return std::stod(items.at(i).atom); }
  const std::string& head() const { return items.at(0).atom; }
};

/// All top-level lists of a datagram.
std::vector<Sexp> parse_sexps(std::string_view text);

}  // namespace fullback::sim::test
