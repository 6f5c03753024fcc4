// (fullstate TIME (pmode M) (vmode Q W) (count ...) (arm ...) (score A B) ((b) ...) PLAYER...)
// in the v18/19 layout (docs/protocol.md §6.4); items are matched by name, so the older layouts
// with fewer items decode as well.
#include "parsers.h"
#include "player_entry.h"

namespace fullback::protocol::detail {

std::optional<PlayMode> find_play_mode(std::string_view name, PlayMode& last) {
  if (play_mode_name(last) == name) return last;
  const std::optional<PlayMode> m = parse_play_mode(name);
  if (m) last = *m;
  return m;
}

namespace {

bool parse_player(SexpTokenizer& c, FullstatePlayer& p, ParseError& e) {
  // Name: (p l|r UNUM [g] TYPE); protocol 8-12 wrote "g" instead of the type.
  std::string_view side;
  if (!c.atom(side) || side.size() != 1 || (side[0] != 'l' && side[0] != 'r'))
    return fail(c, e, "bad player side");
  p.side = side[0] == 'l' ? Side::Left : Side::Right;
  if (!c.integer(p.unum)) return fail(c, e, "bad player number");
  p.goalie = c.keyword("g");
  p.type_id = 0;
  if (!c.close()) {
    if (!c.integer(p.type_id) || !c.close()) return fail(c, e, "bad player type");
  }
  if (!parse_player_numbers(c, p, std::array{&p.arm_dist, &p.arm_dir_rad}, e)) return false;
  p.focus_dist = p.focus_dir = 0;
  while (!c.close()) {
    if (c.open()) {
      std::string_view name;
      if (!c.atom(name)) return fail(c, e, "bad player item");
      bool ok;
      if (is(name, "stamina")) {
        ok = c.number(p.stamina) && c.number(p.effort) && c.number(p.recovery);
        if (ok && !c.number(p.capacity)) p.capacity = 0;
      } else if (is(name, "focus_point")) {
        ok = c.number(p.focus_dist) && c.number(p.focus_dir);
      } else {
        if (!c.skip_to_close()) return fail(c, e, "bad player item");
        continue;
      }
      if (!ok || !c.close()) return fail(c, e, "bad player value");
      continue;
    }
    if (!parse_player_flag(c, p, e)) return false;
  }
  return true;
}

}  // namespace

bool parse_fullstate(SexpTokenizer& c, FullstateMessage& m, PlayMode& last_mode, ParseError& e) {
  m.player_count = 0;
  if (!c.integer(m.time)) return fail(c, e, "bad time");
  while (!c.close()) {
    if (!c.open()) return fail(c, e, "expected item");
    if (c.open()) {  // an object: ((b) ...) or ((p ...) ...)
      std::string_view kind;
      if (!c.atom(kind)) return fail(c, e, "bad object name");
      if (is(kind, "b")) {
        if (!parse_ball_object(c, m, e)) return false;
      } else if (is(kind, "p")) {
        if (m.player_count == static_cast<int>(m.players.size())) return fail(c, e, "too many players");
        if (!parse_player(c, m.players[static_cast<std::size_t>(m.player_count)], e)) return false;
        ++m.player_count;
      } else {
        return fail(c, e, "unknown object");
      }
      continue;
    }
    std::string_view name;
    if (!c.atom(name)) return fail(c, e, "bad item");
    bool ok = true;
    if (is(name, "pmode")) {
      std::string_view mode;
      if (!c.atom(mode)) return fail(c, e, "bad play mode");
      const std::optional<PlayMode> pm = find_play_mode(mode, last_mode);
      if (!pm) return fail(c, e, "unknown play mode");
      m.play_mode = *pm;
    } else if (is(name, "vmode")) {
      std::string_view qs, ws;
      if (!c.atom(qs) || !c.atom(ws)) return fail(c, e, "bad view mode");
      if (is(qs, "high")) m.view_quality = ViewQuality::High;
      else if (is(qs, "low")) m.view_quality = ViewQuality::Low;
      else return fail(c, e, "bad view quality");
      const std::optional<ViewWidth> w = parse_view_width(ws);
      if (!w) return fail(c, e, "bad view width");
      m.view_width = *w;
    } else if (is(name, "count")) {
      int* const counts[] = {&m.kick_count, &m.dash_count, &m.turn_count, &m.catch_count, &m.move_count,
                             &m.turn_neck_count, &m.change_view_count, &m.say_count, &m.change_focus_count};
      int n = 0;
      while (n < 9 && c.integer(*counts[n])) ++n;
      if (n < 8) return fail(c, e, "bad count");
      if (n == 8) m.change_focus_count = 0;
    } else if (is(name, "arm")) {
      if (!parse_arm(c, m.arm_movable, m.arm_expires, m.arm_target_dist, m.arm_target_dir, m.arm_count, e))
        return false;
      continue;
    } else if (is(name, "score")) {
      ok = c.integer(m.our_score) && c.integer(m.their_score);
    } else if (is(name, "ball")) {  // protocol 5-7
      ok = c.number(m.ball_x) && c.number(m.ball_y) && c.number(m.ball_vx) && c.number(m.ball_vy);
    } else {
      if (!c.skip_to_close()) return fail(c, e, "bad item");
      continue;
    }
    if (!ok || !c.close()) return fail(c, e, "bad value");
  }
  return true;
}

}  // namespace fullback::protocol::detail
