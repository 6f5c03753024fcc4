// (hear ...) in all its player, coach and trainer forms (docs/protocol.md §6.3, §11, §12).
#include "parsers.h"

namespace fullback::protocol::detail {
namespace {

/// The play mode a referee token announces: a mode name, or goal_l_N / goal_r_N.
std::optional<PlayMode> referee_play_mode(std::string_view token) {
  if (token.size() > 7 && token.substr(0, 5) == "goal_" && token[6] == '_' &&
      (token[5] == 'l' || token[5] == 'r')) {
    int n = 0;
    if (parse_int(token.substr(7), n)) return token[5] == 'l' ? PlayMode::Goal_l : PlayMode::Goal_r;
  }
  return parse_play_mode(token);
}

/// The message text: a quoted string, a bare word, or (for clang) a whole list, raw.
bool parse_text(SexpTokenizer& c, std::string_view& out, ParseError& e) {
  if (c.peek_open()) {
    const std::size_t from = c.offset();
    if (!c.skip_value()) return fail(c, e, "bad message list");
    out = c.slice(from);
    return true;
  }
  if (!c.text(out)) return fail(c, e, "bad message text");
  return true;
}

bool finish_referee(SexpTokenizer& c, HearMessage& m, ParseError& e) {
  m.sender = HearMessage::Sender::Referee;
  if (!parse_text(c, m.text, e)) return false;
  if (const std::optional<PlayMode> pm = referee_play_mode(m.text)) {
    m.has_play_mode = true;
    m.play_mode = *pm;
  }
  return true;
}

}  // namespace

bool parse_hear(SexpTokenizer& c, HearMessage& m, ParseError& e) {
  m = HearMessage{};
  if (c.keyword("referee")) {  // trainer: (hear referee TIME MSG)
    if (!c.integer(m.time)) return fail(c, e, "bad time");
    if (!finish_referee(c, m, e)) return false;
    return c.close() || fail(c, e, "expected ')'");
  }
  if (!c.integer(m.time)) return fail(c, e, "bad time");
  if (c.open()) {  // coach / trainer: (hear TIME (p "TEAM" UNUM [goalie]) "MSG")
    if (!c.keyword("p") || !c.text(m.team)) return fail(c, e, "bad speaker");
    if (!c.close()) {
      if (!c.integer(m.unum)) return fail(c, e, "bad speaker number");
      m.goalie = c.keyword("goalie");
      if (!c.close()) return fail(c, e, "bad speaker");
    }
    m.sender = HearMessage::Sender::Unknown;
    if (!parse_text(c, m.text, e)) return false;
    return c.close() || fail(c, e, "expected ')'");
  }
  if (c.number(m.dir)) m.has_dir = true;
  std::string_view who;
  if (!c.atom(who)) return fail(c, e, "bad sender");
  using S = HearMessage::Sender;
  if (is(who, "referee") && !m.has_dir) {
    if (!finish_referee(c, m, e)) return false;
  } else if (is(who, "self") && !m.has_dir) {
    m.sender = S::Self;
    if (!parse_text(c, m.text, e)) return false;
  } else if (is(who, "coach") && !m.has_dir) {
    m.sender = S::Coach;
    if (!parse_text(c, m.text, e)) return false;
  } else if ((is(who, "online_coach_left") || is(who, "online_coach_right")) && !m.has_dir) {
    m.sender = is(who, "online_coach_left") ? S::OnlineCoachLeft : S::OnlineCoachRight;
    if (!parse_text(c, m.text, e)) return false;
  } else if (is(who, "our")) {
    m.sender = S::Teammate;
    if (!c.integer(m.unum)) return fail(c, e, "bad teammate number");
    if (c.peek_close()) m.partial = true;
    else if (!parse_text(c, m.text, e)) return false;
  } else if (is(who, "opp")) {
    m.sender = S::Opponent;
    if (c.peek_close()) m.partial = true;
    else if (!parse_text(c, m.text, e)) return false;
  } else {
    return fail(c, e, "unknown sender");
  }
  return c.close() || fail(c, e, "expected ')'");
}

}  // namespace fullback::protocol::detail
