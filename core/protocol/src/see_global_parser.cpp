// (see_global TIME ((g r) X Y) ((g l) X Y) ((b) X Y VX VY)
//   ((p "TEAM" UNUM [goalie]) X Y VX VY BODY NECK [POINTDIR] [t|k|f] [r|y]) ...)
// for the online coach and the trainer (protocol.md §11).
#include "parsers.h"

namespace fullback::protocol::detail {
namespace {

bool parse_global_player(SexpTokenizer& c, GlobalPlayer& p, ParseError& e) {
  if (!c.text(p.team)) return fail(c, e, "bad player team");
  if (!c.integer(p.unum)) return fail(c, e, "bad player number");
  p.goalie = c.keyword("goalie");
  if (!c.close()) return fail(c, e, "bad player name");
  double v[7];
  int n = 0;
  while (n < 7 && c.number(v[n])) ++n;
  if (n != 6 && n != 7) return fail(c, e, "bad player fields");
  p.x = v[0]; p.y = v[1]; p.vx = v[2]; p.vy = v[3]; p.body = v[4]; p.neck = v[5];
  p.pointing = n == 7;
  p.point_dir = n == 7 ? v[6] : 0;
  p.tackling = p.kicking = p.charged = false;
  p.card = Card::None;
  while (!c.close()) {
    std::string_view flag;
    if (!c.atom(flag) || flag.size() != 1) return fail(c, e, "bad player flag");
    switch (flag[0]) {
      case 't': p.tackling = true; break;
      case 'k': p.kicking = true; break;
      case 'f': p.charged = true; break;
      case 'y': p.card = Card::Yellow; break;
      case 'r': p.card = Card::Red; break;
      default: return fail(c, e, "bad player flag");
    }
  }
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
      if (!c.close() || !c.number(m.ball_x) || !c.number(m.ball_y) || !c.number(m.ball_vx) ||
          !c.number(m.ball_vy) || !c.close())
        return fail(c, e, "bad ball");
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
