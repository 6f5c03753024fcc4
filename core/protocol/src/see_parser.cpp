// (see TIME OBJ...) for players, protocol 18/19 short names; the long names of old
// protocols ((flag c), (goal r), (ball), (player T N), (line r)) are accepted too.
#include "parsers.h"

namespace fullback::protocol::detail {
namespace {

enum class ObjKind : std::uint8_t { Flag, Goal, CloseFlag, CloseGoal, Ball, CloseBall, Player, ClosePlayer, Line };

bool is1(std::string_view s, char c) { return s.size() == 1 && s[0] == c; }

/// Distance marker of the outer flags: "10".."50" -> 1..5 (max 5), else 0.
int tens(std::string_view s, int max) {
  if (s.size() != 2 || s[1] != '0') return 0;
  const int v = s[0] - '0';
  return v >= 1 && v <= max ? v : 0;
}

/// Landmark id from the words after "f" (docs/protocol.md §6.1.2 order), or -1.
int flag_id(const std::string_view* w, int n) {
  if (n == 1) return is1(w[0], 'c') ? 0 : -1;
  if (w[0].size() != 1) return -1;
  const char a = w[0][0];
  if (n == 2) {
    if (w[1].size() != 1) return -1;
    const char b = w[1][0];
    switch (a) {
      case 'c': return b == 't' ? 1 : b == 'b' ? 2 : -1;
      case 'r': return b == 't' ? 3 : b == 'b' ? 4 : b == '0' ? 41 : -1;
      case 'l': return b == 't' ? 5 : b == 'b' ? 6 : b == '0' ? 48 : -1;
      case 't': return b == '0' ? 19 : -1;
      case 'b': return b == '0' ? 30 : -1;
      default: return -1;
    }
  }
  if (n != 3 || w[1].size() != 1) return -1;
  const char b = w[1][0];
  if (a == 'g' || a == 'p') {
    if (w[2].size() != 1) return -1;
    const char c = w[2][0];
    if (a == 'g') {
      if (b == 'r') return c == 'b' ? 7 : c == 't' ? 9 : -1;
      if (b == 'l') return c == 'b' ? 10 : c == 't' ? 12 : -1;
      return -1;
    }
    const int base = b == 'r' ? 13 : b == 'l' ? 16 : -1;
    if (base < 0) return -1;
    return c == 'b' ? base : c == 'c' ? base + 1 : c == 't' ? base + 2 : -1;
  }
  switch (a) {
    case 't': case 'b': {  // top / bottom touch-line flags, 10..50
      const int k = tens(w[2], 5);
      if (k == 0) return -1;
      const int base = a == 't' ? 19 : 30;
      return b == 'r' ? base + k : b == 'l' ? base + 5 + k : -1;
    }
    case 'r': case 'l': {  // behind the goal lines, 10..30
      const int k = tens(w[2], 3);
      if (k == 0) return -1;
      const int base = a == 'r' ? 41 : 48;
      return b == 't' ? base + k : b == 'b' ? base + 3 + k : -1;
    }
    default: return -1;
  }
}

bool parse_line_id(std::string_view s, LineId& id) {
  if (s.size() != 1) return false;
  switch (s[0]) {
    case 'l': id = LineId::Left; return true;
    case 'r': id = LineId::Right; return true;
    case 't': id = LineId::Top; return true;
    case 'b': id = LineId::Bottom; return true;
    default: return false;
  }
}

// What an object's name says: its kind and, by kind, the landmark, line or player.
struct ObjectName {
  ObjKind kind = ObjKind::Flag;
  int landmark = kLandmarkUnknown;
  LineId line = LineId::Left;
  std::string_view team;
  int unum = 0;
  bool goalie = false;
};

// The numbers after the name, then (players only) the t / k markers.
struct ObjectFields {
  double v[8];
  int n = 0;
  bool tackling = false;
  bool kicking = false;
  // One number = direction only (low quality in old protocols).
  double dist() const { return n >= 2 ? v[0] : 0; }
  double dir() const { return n >= 2 ? v[1] : v[0]; }
};

bool parse_player_name(SexpTokenizer& c, ObjectName& o, ParseError& e) {
  if (!c.close()) {
    if (!c.text(o.team)) return fail(c, e, "bad player team");
    if (!c.close()) {
      if (!c.integer(o.unum) || o.unum < 0) return fail(c, e, "bad player number");
      if (!c.close()) {
        if (!c.keyword("goalie") || !c.close()) return fail(c, e, "bad player name");
        o.goalie = true;
      }
    }
  }
  o.kind = ObjKind::Player;
  return true;
}

// Reads "(name ...)" of one object, the opening "(" already consumed.
bool parse_object_name(SexpTokenizer& c, ObjectName& o, ParseError& e) {
  std::string_view kind;
  if (!c.atom(kind)) return fail(c, e, "bad object name");
  if (is(kind, "f") || is(kind, "flag")) {
    std::string_view w[3];
    int n = 0;
    while (!c.close()) {
      if (n == 3 || !c.atom(w[n])) return fail(c, e, "bad flag name");
      ++n;
    }
    o.landmark = flag_id(w, n);
    if (o.landmark < 0) return fail(c, e, "unknown flag");
    o.kind = ObjKind::Flag;
  } else if (is(kind, "g") || is(kind, "goal")) {
    std::string_view side;
    if (!c.atom(side)) return fail(c, e, "bad goal name");
    if (is1(side, 'r')) o.landmark = 8;
    else if (is1(side, 'l')) o.landmark = 11;
    else return fail(c, e, "bad goal name");
    if (!c.close()) return fail(c, e, "bad goal name");
    o.kind = ObjKind::Goal;
  } else if (is(kind, "b") || is(kind, "ball")) {
    if (!c.close()) return fail(c, e, "bad ball name");
    o.kind = ObjKind::Ball;
  } else if (is(kind, "p") || is(kind, "player")) {
    return parse_player_name(c, o, e);
  } else if (is(kind, "l") || is(kind, "line")) {
    std::string_view which;
    if (!c.atom(which) || !parse_line_id(which, o.line) || !c.close()) return fail(c, e, "bad line name");
    o.kind = ObjKind::Line;
  } else if (kind.size() == 1 && (kind[0] == 'F' || kind[0] == 'G' || kind[0] == 'B' || kind[0] == 'P')) {
    if (!c.close()) return fail(c, e, "bad close object name");
    o.kind = kind[0] == 'F' ? ObjKind::CloseFlag : kind[0] == 'G' ? ObjKind::CloseGoal
           : kind[0] == 'B' ? ObjKind::CloseBall : ObjKind::ClosePlayer;
  } else {
    return fail(c, e, "unknown object");
  }
  return true;
}

// Reads the fields up to and including the object's closing ")".
bool parse_object_fields(SexpTokenizer& c, bool player, ObjectFields& f, ParseError& e) {
  while (true) {
    if (f.n < 8 && c.number(f.v[f.n])) {
      ++f.n;
      continue;
    }
    const Token t = c.peek();
    if (t.kind == TokenKind::Close) { c.consume(t); break; }
    if (t.kind != TokenKind::Atom) return fail(c, e, "bad object field");
    if (player && t.text.size() == 1 && (t.text[0] == 't' || t.text[0] == 'k')) {
      (t.text[0] == 't' ? f.tackling : f.kicking) = true;
    } else {
      return fail(c, e, looks_numeric(t.text) ? "bad number" : "bad object field");
    }
    c.consume(t);
  }
  if (f.n == 0) return fail(c, e, "object without fields");
  return true;
}

// Landmarks and the ball: dist dir [distchg dirchg].
template <class Seen>
void set_distance_and_change(Seen& x, const ObjectFields& f) {
  x.dist = f.dist();
  x.dir = f.dir();
  x.has_change = f.n == 4;
  x.dist_change = f.n == 4 ? f.v[2] : 0;
  x.dir_change = f.n == 4 ? f.v[3] : 0;
}

bool add_landmark(SexpTokenizer& c, const ObjectName& o, const ObjectFields& f, SeeMessage& m, ParseError& e) {
  if (f.n == 3 || f.n > 4) return fail(c, e, "bad landmark fields");
  if (m.landmark_count == static_cast<int>(m.landmarks.size())) return fail(c, e, "too many landmarks");
  SeenLandmark& l = m.landmarks[static_cast<std::size_t>(m.landmark_count++)];
  l.id = static_cast<std::int8_t>(o.landmark);
  l.close = o.kind == ObjKind::CloseFlag || o.kind == ObjKind::CloseGoal;
  l.goal = o.kind == ObjKind::Goal || o.kind == ObjKind::CloseGoal;
  set_distance_and_change(l, f);
  return true;
}

bool add_ball(SexpTokenizer& c, const ObjectName& o, const ObjectFields& f, SeeMessage& m, ParseError& e) {
  if (f.n == 3 || f.n > 4) return fail(c, e, "bad ball fields");
  if (m.has_ball) return fail(c, e, "second ball");
  m.has_ball = true;
  SeenBall& b = m.ball;
  b.close = o.kind == ObjKind::CloseBall;
  set_distance_and_change(b, f);
  return true;
}

bool add_player(SexpTokenizer& c, const ObjectName& o, const ObjectFields& f, SeeMessage& m, ParseError& e) {
  if (m.player_count == static_cast<int>(m.players.size())) return fail(c, e, "too many players");
  // dist dir [distchg dirchg [body head]] [pointdir]: an odd count past the first two
  // means the last number is the pointing direction.
  int rest = f.n >= 2 ? f.n - 2 : 0;
  const bool pointing = (rest & 1) != 0;
  if (pointing) --rest;
  if (rest > 4) return fail(c, e, "bad player fields");
  SeenPlayer& p = m.players[static_cast<std::size_t>(m.player_count++)];
  p.team = o.team;
  p.unum = o.unum;
  p.goalie = o.goalie;
  p.close = o.kind == ObjKind::ClosePlayer;
  p.dist = f.dist();
  p.dir = f.dir();
  p.has_change = rest >= 2;
  p.dist_change = rest >= 2 ? f.v[2] : 0;
  p.dir_change = rest >= 2 ? f.v[3] : 0;
  p.has_body = rest == 4;
  p.body = rest == 4 ? f.v[4] : 0;
  p.head = rest == 4 ? f.v[5] : 0;
  p.pointing = pointing;
  p.point_dir = pointing ? f.v[f.n - 1] : 0;
  p.tackling = f.tackling;
  p.kicking = f.kicking;
  return true;
}

bool add_line(SexpTokenizer& c, const ObjectName& o, const ObjectFields& f, SeeMessage& m, ParseError& e) {
  if (f.n > 2) return fail(c, e, "bad line fields");
  if (m.line_count == static_cast<int>(m.lines.size())) return fail(c, e, "too many lines");
  SeenLine& l = m.lines[static_cast<std::size_t>(m.line_count++)];
  l.id = o.line;
  l.dist = f.dist();
  l.dir = f.dir();
  return true;
}

}  // namespace

bool parse_see(SexpTokenizer& c, SeeMessage& m, ParseError& e) {
  m.landmark_count = 0;
  m.line_count = 0;
  m.player_count = 0;
  m.has_ball = false;
  if (!c.integer(m.time)) return fail(c, e, "bad time");
  while (!c.close()) {
    if (!c.open()) return fail(c, e, "expected object");
    if (!c.open()) return fail(c, e, "expected object name");
    ObjectName o;
    if (!parse_object_name(c, o, e)) return false;
    ObjectFields f;
    const bool player = o.kind == ObjKind::Player || o.kind == ObjKind::ClosePlayer;
    if (!parse_object_fields(c, player, f, e)) return false;
    bool ok = false;
    switch (o.kind) {
      case ObjKind::Flag: case ObjKind::Goal: case ObjKind::CloseFlag: case ObjKind::CloseGoal:
        ok = add_landmark(c, o, f, m, e);
        break;
      case ObjKind::Ball: case ObjKind::CloseBall: ok = add_ball(c, o, f, m, e); break;
      case ObjKind::Player: case ObjKind::ClosePlayer: ok = add_player(c, o, f, m, e); break;
      case ObjKind::Line: ok = add_line(c, o, f, m, e); break;
    }
    if (!ok) return false;
  }
  return true;
}

}  // namespace fullback::protocol::detail
