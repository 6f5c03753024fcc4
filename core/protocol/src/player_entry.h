#pragma once
// Internal: what a fullstate player entry and a see_global player entry have in common
// (docs/protocol.md §6.4, §11): after the name, X Y VX VY BODY NECK and optional pointing numbers,
// then one-letter flags; and the ball object ((b) X Y VX VY). Templates, because
// FullstatePlayer / GlobalPlayer and FullstateMessage / SeeGlobalMessage name these fields alike.
#include <array>
#include <cstddef>

#include "parsers.h"

namespace fullback::protocol::detail {

/// X Y VX VY BODY NECK, then either all the optional numbers (the player is pointing) or none;
/// the optional fields are 0 when absent.
template <class Player, std::size_t N>
bool parse_player_numbers(SexpTokenizer& c, Player& p, const std::array<double*, N>& optional, ParseError& e) {
  double v[6 + N];
  std::size_t n = 0;
  while (n < 6 + N && c.number(v[n])) ++n;
  if (n != 6 && n != 6 + N) return fail(c, e, "bad player fields");
  p.x = v[0]; p.y = v[1]; p.vx = v[2]; p.vy = v[3]; p.body = v[4]; p.neck = v[5];
  p.pointing = n == 6 + N;
  for (std::size_t i = 0; i < N; ++i) *optional[i] = p.pointing ? v[6 + i] : 0;
  p.tackling = p.kicking = p.charged = false;  // the flags, if any, follow
  p.card = Card::None;
  return true;
}

/// One flag after the numbers: t (tackling), k (kicking), f (charged with a foul), y / r (card).
template <class Player>
bool parse_player_flag(SexpTokenizer& c, Player& p, ParseError& e) {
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
  return true;
}

/// The rest of ((b) X Y VX VY) after the "b".
template <class Message>
bool parse_ball_object(SexpTokenizer& c, Message& m, ParseError& e) {
  if (!c.close() || !c.number(m.ball_x) || !c.number(m.ball_y) || !c.number(m.ball_vx) || !c.number(m.ball_vy) ||
      !c.close())
    return fail(c, e, "bad ball");
  return true;
}

}  // namespace fullback::protocol::detail
