// (server_param (name value)...), (player_param ...), (player_type (id N)(name value)...):
// every entry is applied with core/param_wire's tables. Entries we cannot apply (unknown
// name, bad value, missing value) are counted, never fatal: a newer server may send more.
#include "parsers.h"

#include <fullback/param_wire/param_table.h>

namespace fullback::protocol::detail {
namespace {

using param_wire::ParamSetResult;
using param_wire::set_param;

template <class Target>
bool parse_entries(SexpTokenizer& c, Target& target, std::uint64_t& param_errors, ParseError& e) {
  while (!c.close()) {
    std::string_view name, value;
    if (!c.open() || !c.atom(name)) return fail(c, e, "bad parameter entry");
    if (!c.text(value)) {  // no value, or a list as value
      ++param_errors;
      if (!c.skip_to_close()) return fail(c, e, "bad parameter entry");
      continue;
    }
    if (!c.close()) {  // more than one value
      ++param_errors;
      if (!c.skip_to_close()) return fail(c, e, "bad parameter entry");
      continue;
    }
    if (set_param(target, name, value) != ParamSetResult::Ok) ++param_errors;
  }
  return true;
}

}  // namespace

bool parse_server_params(SexpTokenizer& c, ServerParams& p, std::uint64_t& param_errors, ParseError& e) {
  return parse_entries(c, p, param_errors, e);
}

bool parse_player_params(SexpTokenizer& c, PlayerParams& p, std::uint64_t& param_errors, ParseError& e) {
  return parse_entries(c, p, param_errors, e);
}

bool parse_player_type(SexpTokenizer& c, PlayerType& t, std::uint64_t& param_errors, ParseError& e) {
  return parse_entries(c, t, param_errors, e);
}

}  // namespace fullback::protocol::detail
