#include <fullback/sim/server/param_messages.h>

#include <limits>
#include <span>
#include <string_view>

#include <fullback/param_wire/param_table.h>

namespace fullback::sim::server {
namespace {

using param_wire::ParamEntry;

template <class Struct>
void write_value(TextBuffer& out, const Struct& s, const ParamEntry<Struct>& e) {
  std::visit([&](auto member) {
    using M = std::remove_cvref_t<decltype(s.*member)>;
    if constexpr (std::is_same_v<M, double>) out.put_num(s.*member);
    else if constexpr (std::is_same_v<M, int>) out.put_int(s.*member);
    else if constexpr (std::is_same_v<M, bool>) out.put_int((s.*member) ? 1 : 0);
    else out.put('"').put(s.*member).put('"');
  }, e.member);
}

// "(<head> (name value)(name value)...)": the entries of `table` that protocol `version` is
// sent, each value written by `write(entry)`.
template <class Struct, class WriteValue>
void write_entries(TextBuffer& out, std::string_view head, std::span<const ParamEntry<Struct>> table,
                   int version, WriteValue write) {
  out.put('(').put(head).put(' ');
  for (const auto& e : table) {
    if (e.since > version) continue;
    out.put('(').put(e.name).put(' ');
    write(e);
    out.put(')');
  }
  out.put(')');
}

}  // namespace

void write_server_param(TextBuffer& out, const ServerParams& p, int version) {
  write_entries(out, "server_param", param_wire::server_param_table(), version,
                [&](const auto& e) { write_value(out, p, e); });
}

void write_player_param(TextBuffer& out, const PlayerParams& p, int seed_used) {
  // Every client gets every entry.
  write_entries(out, "player_param", param_wire::player_param_table(), std::numeric_limits<int>::max(),
                [&](const auto& e) {
                  if (e.name == "random_seed") out.put_int(seed_used);
                  else write_value(out, p, e);
                });
}

void write_player_type(TextBuffer& out, const PlayerType& t, int version) {
  write_entries(out, "player_type", param_wire::player_type_table(), version,
                [&](const auto& e) { write_value(out, t, e); });
}

}  // namespace fullback::sim::server
