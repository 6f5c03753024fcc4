// docs/protocol.md lists the server_param and player_param entries (name, type, default,
// version) for a reader; the SDK's parameter lists are the source. The two agree, entry by entry.
#include <fullback/param_wire/param_table.h>

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace fullback::param_wire {
namespace {

struct DocEntry {
  std::string type, default_text, since;
};

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(' ');
  if (b == std::string_view::npos) return {};
  return std::string(s.substr(b, s.find_last_not_of(' ') - b + 1));
}

// The rows "| name | t | default | v | name | t | default | v |" between two headings.
std::map<std::string, DocEntry> documented(std::string_view from_heading, std::string_view to_heading) {
  std::ifstream in(FULLBACK_PROTOCOL_MD);
  EXPECT_TRUE(in) << "cannot read " << FULLBACK_PROTOCOL_MD;
  std::map<std::string, DocEntry> out;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.starts_with(from_heading)) inside = true;
    else if (line.starts_with(to_heading)) inside = false;
    if (!inside || !line.starts_with("| ")) continue;
    std::vector<std::string> cells;
    std::stringstream row(line.substr(1));
    for (std::string cell; std::getline(row, cell, '|');) cells.push_back(trim(cell));
    if (cells.size() < 8 || cells[0] == "name") continue;
    for (std::size_t i = 0; i + 3 < cells.size(); i += 4)
      if (!cells[i].empty()) out[cells[i]] = {cells[i + 1], cells[i + 2], cells[i + 3]};
  }
  return out;
}

// What a server without options prints for the member, and its type letter.
template <class Struct>
DocEntry printed_default(const ParamEntry<Struct>& e) {
  const Struct defaults;
  return std::visit(
      [&](auto member) -> DocEntry {
        using M = std::remove_cvref_t<decltype(defaults.*member)>;
        const std::string since = std::to_string(e.since);
        if constexpr (std::is_same_v<M, double>) return {"d", format_param_value(defaults.*member), since};
        else if constexpr (std::is_same_v<M, int>) return {"i", std::to_string(defaults.*member), since};
        else if constexpr (std::is_same_v<M, bool>) return {"b", (defaults.*member) ? "1" : "0", since};
        else return {"s", "\"" + (defaults.*member) + "\"", since};
      },
      e.member);
}

template <class Struct>
void expect_documented(std::span<const ParamEntry<Struct>> table, const std::map<std::string, DocEntry>& docs) {
  EXPECT_EQ(docs.size(), table.size());
  for (const auto& e : table) {
    const std::string name(e.name);
    const auto it = docs.find(name);
    ASSERT_NE(it, docs.end()) << name << " is not in docs/protocol.md";
    const DocEntry want = printed_default(e);
    EXPECT_EQ(it->second.type, want.type) << name;
    EXPECT_EQ(it->second.since, want.since) << name;
    if (name == "random_seed") continue;  // documented as "the seed used": the message carries it
    EXPECT_EQ(it->second.default_text, want.default_text) << name;
  }
}

TEST(ParamDocs, ServerParamTableOfProtocolMdIsTheWireTable) {
  expect_documented(server_param_table(), documented("## 4. server_param", "## 5."));
}

TEST(ParamDocs, PlayerParamTableOfProtocolMdIsTheWireTable) {
  expect_documented(player_param_table(), documented("### 5.1 player_param", "### 5.2"));
}

}  // namespace
}  // namespace fullback::param_wire
