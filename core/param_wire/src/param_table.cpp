#include <fullback/param_wire/param_table.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

namespace fullback::param_wire {
namespace {

// The tables, made from the SDK's parameter lists; the .def files are included for their rows.
#define FULLBACK_PARAM(type, name, default_value, since) {#name, since, &ServerParams::name},
constexpr ParamEntry<ServerParams> kServerParams[] = {
#include <fullback/sdk/params/server.def>
};
#undef FULLBACK_PARAM
#define FULLBACK_PARAM(type, name, default_value, since) {#name, since, &PlayerParams::name},
constexpr ParamEntry<PlayerParams> kPlayerParams[] = {
#include <fullback/sdk/params/player.def>
};
#undef FULLBACK_PARAM
#define FULLBACK_PARAM(type, name, default_value, since) {#name, since, &PlayerType::name},
constexpr ParamEntry<PlayerType> kPlayerTypeFields[] = {
#include <fullback/sdk/params/player_type.def>
};
#undef FULLBACK_PARAM

bool parse_double(std::string_view s, double& out) {
  if (s.empty()) return false;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && ptr == s.data() + s.size();
}

bool parse_bool(std::string_view s, bool& out) {
  if (s == "1" || s == "true" || s == "on") { out = true; return true; }
  if (s == "0" || s == "false" || s == "off") { out = false; return true; }
  return false;
}

// A whole number that fits an int ("3" or "3.0"); anything larger would be undefined to convert.
bool parse_whole_int(std::string_view s, double& out) {
  return parse_double(s, out) && out == std::floor(out) && out >= std::numeric_limits<int>::min() &&
         out <= std::numeric_limits<int>::max();
}

std::string_view unquote(std::string_view s) {
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') return s.substr(1, s.size() - 2);
  return s;
}

template <class Struct>
ParamSetResult set_member(const ParamEntry<Struct>& entry, Struct& p, std::string_view value) {
  return std::visit(
      [&](auto member) -> ParamSetResult {
        using T = std::remove_reference_t<decltype(p.*member)>;
        if constexpr (std::is_same_v<T, double>) {
          double v;
          if (!parse_double(value, v)) return ParamSetResult::BadValue;
          p.*member = v;
        } else if constexpr (std::is_same_v<T, int>) {
          double v;  // the server prints ints as ints, but accept "3.0" from hand-written options
          if (!parse_whole_int(value, v)) return ParamSetResult::BadValue;
          p.*member = static_cast<int>(v);
        } else if constexpr (std::is_same_v<T, bool>) {
          bool v;
          if (!parse_bool(value, v)) return ParamSetResult::BadValue;
          p.*member = v;
        } else {
          p.*member = std::string(unquote(value));
        }
        return ParamSetResult::Ok;
      },
      entry.member);
}

// The server and player tables are sorted by name, as the server sends them.
template <class Struct>
ParamSetResult set_from_sorted_table(std::span<const ParamEntry<Struct>> table, Struct& p, std::string_view name,
                                     std::string_view value) {
  const auto it = std::lower_bound(table.begin(), table.end(), name,
                                   [](const ParamEntry<Struct>& e, std::string_view n) { return e.name < n; });
  if (it == table.end() || it->name != name) return ParamSetResult::UnknownName;
  return set_member(*it, p, value);
}

}  // namespace

std::span<const ParamEntry<ServerParams>> server_param_table() { return kServerParams; }
std::span<const ParamEntry<PlayerParams>> player_param_table() { return kPlayerParams; }
std::span<const ParamEntry<PlayerType>> player_type_table() { return kPlayerTypeFields; }

ParamSetResult set_param(ServerParams& p, std::string_view name, std::string_view value) {
  return set_from_sorted_table(server_param_table(), p, name, value);
}

ParamSetResult set_param(PlayerParams& p, std::string_view name, std::string_view value) {
  return set_from_sorted_table(player_param_table(), p, name, value);
}

ParamSetResult set_param(PlayerType& t, std::string_view name, std::string_view value) {
  if (name == "id") {
    double v;
    if (!parse_whole_int(value, v) || v < 0) return ParamSetResult::BadValue;
    t.id = static_cast<int>(v);
    return ParamSetResult::Ok;
  }
  for (const ParamEntry<PlayerType>& e : player_type_table())
    if (e.name == name) return set_member(e, t, value);
  return ParamSetResult::UnknownName;
}

std::string format_param_value(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);  // %g == iostream default precision 6
  return buf;
}

}  // namespace fullback::param_wire
