// (see_global TIME ((g r) X Y) ((g l) X Y) ((b) X Y VX VY)
//   ((p "TEAM" UNUM [goalie]) X Y VX VY BODY NECK [POINTDIR] [t|k|f] [r|y]) ...)
// for the online coach and the trainer (docs/protocol.md §11).
#include "parsers.h"
#include "player_entry.h"

namespace fullback::protocol::detail {
namespace {

bool parse_global_player(SexpTokenizer& c, GlobalPlayer& p, ParseError& e) {
  if (!c.text(p.team)) return fail(c, e, "bad player team");
  if (!c.integer(p.unum)) return fail(c, e, "bad player number");
  p.goalie = c.keyword("goalie");
  if (!c.close()) return fail(c, e, "bad player name");
  if (!parse_player_numbers(c, p, std::array{&p.point_dir}, e)) return false;
  while (!c.close())
    if (!parse_player_flag(c, p, e)) return false;
  return true;
}

}  // namespace

bool parse_see_global(SexpTokenizer& c, SeeGlobalMessage& m, ParseError& e) {
  m.has_ball = false;
  m.player_count = 0;
  if (!c.integer(m.time)) return fail(c, e, "bad time");
  while (!c.close()) {
    if (!c.open() || !c.open()) return fail(c, e, "expected object");
    std::string_view kind;
    if (!c.atom(kind)) return fail(c, e, "bad object name");
    if (is(kind, "g")) {  // goals: fixed positions, skipped
      if (!c.skip_to_close() || !c.skip_to_close()) return fail(c, e, "bad goal");
    } else if (is(kind, "b")) {
      if (!parse_ball_object(c, m, e)) return false;
      m.has_ball = true;
    } else if (is(kind, "p")) {
      if (m.player_count == static_cast<int>(m.players.size())) return fail(c, e, "too many players");
      if (!parse_global_player(c, m.players[static_cast<std::size_t>(m.player_count)], e)) return false;
      ++m.player_count;
    } else {
      return fail(c, e, "unknown object");
    }
  }
  return true;
}

}  // namespace fullback::protocol::detail
