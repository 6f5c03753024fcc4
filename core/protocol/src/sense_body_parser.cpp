// (sense_body TIME (item ...) ...): items are matched by name in any order, so older
// layouts (fewer items) decode too; unknown items are skipped.
#include "parsers.h"

namespace fullback::protocol::detail {

bool parse_card(std::string_view s, Card& out) {
  if (is(s, "none")) out = Card::None;
  else if (is(s, "yellow")) out = Card::Yellow;
  else if (is(s, "red")) out = Card::Red;
  else return false;
  return true;
}

bool parse_arm(SexpTokenizer& c, int& movable, int& expires, double& target_dist, double& target_dir,
               int& count, ParseError& e) {
  while (!c.close()) {
    std::string_view name;
    if (!c.open() || !c.atom(name)) return fail(c, e, "bad arm item");
    bool ok;
    if (is(name, "movable")) ok = c.integer(movable);
    else if (is(name, "expires")) ok = c.integer(expires);
    else if (is(name, "target")) ok = c.number(target_dist) && c.number(target_dir);
    else if (is(name, "count")) ok = c.integer(count);
    else { if (!c.skip_to_close()) return fail(c, e, "bad arm item"); continue; }
    if (!ok || !c.close()) return fail(c, e, "bad arm value");
  }
  return true;
}

namespace {

bool parse_focus(SexpTokenizer& c, SenseBodyMessage& m, ParseError& e) {
  while (!c.close()) {
    std::string_view name;
    if (!c.open() || !c.atom(name)) return fail(c, e, "bad focus item");
    if (is(name, "target")) {
      std::string_view who;
      if (!c.atom(who)) return fail(c, e, "bad focus target");
      if (is(who, "none")) {
        m.focus_side = Side::Neutral;
        m.focus_unum = 0;
      } else {
        if (is(who, "l")) m.focus_side = Side::Left;
        else if (is(who, "r")) m.focus_side = Side::Right;
        else return fail(c, e, "bad focus target");
        if (!c.integer(m.focus_unum)) return fail(c, e, "bad focus target");
      }
    } else if (is(name, "count")) {
      if (!c.integer(m.focus_count)) return fail(c, e, "bad focus count");
    } else {
      if (!c.skip_to_close()) return fail(c, e, "bad focus item");
      continue;
    }
    if (!c.close()) return fail(c, e, "bad focus item");
  }
  return true;
}

bool parse_tackle(SexpTokenizer& c, SenseBodyMessage& m, ParseError& e) {
  while (!c.close()) {
    std::string_view name;
    if (!c.open() || !c.atom(name)) return fail(c, e, "bad tackle item");
    bool ok;
    if (is(name, "expires")) ok = c.integer(m.tackle_expires);
    else if (is(name, "count")) ok = c.integer(m.tackle_count);
    else { if (!c.skip_to_close()) return fail(c, e, "bad tackle item"); continue; }
    if (!ok || !c.close()) return fail(c, e, "bad tackle value");
  }
  return true;
}

bool parse_collision(SexpTokenizer& c, SenseBodyMessage& m, ParseError& e) {
  m.collision_ball = m.collision_player = m.collision_post = false;
  if (c.keyword("none")) return c.close() || fail(c, e, "bad collision");
  while (!c.close()) {
    std::string_view what;
    if (!c.open() || !c.atom(what) || !c.close()) return fail(c, e, "bad collision");
    if (is(what, "ball")) m.collision_ball = true;
    else if (is(what, "player")) m.collision_player = true;
    else if (is(what, "post")) m.collision_post = true;
    else return fail(c, e, "bad collision");
  }
  return true;
}

bool parse_foul(SexpTokenizer& c, SenseBodyMessage& m, ParseError& e) {
  while (!c.close()) {
    std::string_view name;
    if (!c.open() || !c.atom(name)) return fail(c, e, "bad foul item");
    if (is(name, "charged")) {
      if (!c.integer(m.foul_charged)) return fail(c, e, "bad foul charged");
    } else if (is(name, "card")) {
      std::string_view card;
      if (!c.atom(card) || !parse_card(card, m.card)) return fail(c, e, "bad card");
    } else {
      if (!c.skip_to_close()) return fail(c, e, "bad foul item");
      continue;
    }
    if (!c.close()) return fail(c, e, "bad foul item");
  }
  return true;
}

bool parse_view_mode(SexpTokenizer& c, ViewQuality& q, ViewWidth& w, ParseError& e) {
  std::string_view qs, ws;
  if (!c.atom(qs) || !c.atom(ws)) return fail(c, e, "bad view mode");
  if (is(qs, "high")) q = ViewQuality::High;
  else if (is(qs, "low")) q = ViewQuality::Low;
  else return fail(c, e, "bad view quality");
  if (is(ws, "normal")) w = ViewWidth::Normal;
  else if (is(ws, "narrow")) w = ViewWidth::Narrow;
  else if (is(ws, "wide")) w = ViewWidth::Wide;
  else return fail(c, e, "bad view width");
  return c.close() || fail(c, e, "bad view mode");
}

/// The counter item called `name` ("kick", "dash", ...), or nullptr.
int* counter_for(std::string_view name, SenseBodyMessage& m) {
  switch (name.size()) {
    case 3:
      if (is(name, "say")) return &m.say_count;
      return nullptr;
    case 4:
      if (is(name, "kick")) return &m.kick_count;
      if (is(name, "dash")) return &m.dash_count;
      if (is(name, "turn")) return &m.turn_count;
      if (is(name, "move")) return &m.move_count;
      return nullptr;
    case 5:
      if (is(name, "catch")) return &m.catch_count;
      return nullptr;
    case 9:
      if (is(name, "turn_neck")) return &m.turn_neck_count;
      return nullptr;
    case 11:
      if (is(name, "change_view")) return &m.change_view_count;
      return nullptr;
    case 12:
      if (is(name, "change_focus")) return &m.change_focus_count;
      return nullptr;
    default:
      return nullptr;
  }
}

}  // namespace

bool parse_sense_body(SexpTokenizer& c, SenseBodyMessage& m, ParseError& e) {
  m = SenseBodyMessage{};
  if (!c.integer(m.time)) return fail(c, e, "bad time");
  while (!c.close()) {
    std::string_view name;
    if (!c.open() || !c.atom(name)) return fail(c, e, "bad item");
    if (int* counter = counter_for(name, m)) {
      if (!c.integer(*counter) || !c.close()) return fail(c, e, "bad counter");
      continue;
    }
    bool ok = true;
    if (is(name, "view_mode")) {
      if (!parse_view_mode(c, m.view_quality, m.view_width, e)) return false;
      continue;
    } else if (is(name, "stamina")) {
      ok = c.number(m.stamina) && c.number(m.effort);
      if (ok && !c.number(m.capacity)) m.capacity = 0;
    } else if (is(name, "speed")) {
      ok = c.number(m.speed);
      if (ok && !c.number(m.speed_dir)) m.speed_dir = 0;
    } else if (is(name, "head_angle")) {
      ok = c.number(m.neck);
    } else if (is(name, "arm")) {
      if (!parse_arm(c, m.arm_movable, m.arm_expires, m.arm_target_dist, m.arm_target_dir, m.arm_count, e))
        return false;
      continue;
    } else if (is(name, "focus")) {
      if (!parse_focus(c, m, e)) return false;
      continue;
    } else if (is(name, "tackle")) {
      if (!parse_tackle(c, m, e)) return false;
      continue;
    } else if (is(name, "collision")) {
      if (!parse_collision(c, m, e)) return false;
      continue;
    } else if (is(name, "foul")) {
      if (!parse_foul(c, m, e)) return false;
      continue;
    } else if (is(name, "focus_point")) {
      ok = c.number(m.focus_dist) && c.number(m.focus_dir);
    } else {
      if (!c.skip_to_close()) return fail(c, e, "bad item");
      continue;
    }
    if (!ok || !c.close()) return fail(c, e, "bad value");
  }
  return true;
}

}  // namespace fullback::protocol::detail
