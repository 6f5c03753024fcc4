// Command encoder. Numbers are printed as C++ iostreams do by default (6 significant digits,
// no trailing zeros, "-0" kept), which is what helios-base sends, so recorded commands
// re-encode to the same bytes.
#include <fullback/protocol/encoder.h>

#include <charconv>
#include <cmath>
#include <type_traits>

namespace fullback::protocol {
namespace {

/// Appends into the caller's buffer; remembers overflow instead of writing past the end.
class Writer {
 public:
  explicit Writer(std::span<char> out) : begin_(out.data()), p_(out.data()), end_(out.data() + out.size()) {}

  void put(std::string_view s) {
    if (static_cast<std::size_t>(end_ - p_) < s.size()) { overflow_ = true; return; }
    for (char c : s) *p_++ = c;
  }
  void put(char c) {
    if (p_ == end_) { overflow_ = true; return; }
    *p_++ = c;
  }
  void number(double v) {
    const auto r = std::to_chars(p_, end_, v, std::chars_format::general, 6);
    if (r.ec != std::errc{}) { overflow_ = true; return; }
    p_ = r.ptr;
  }
  void integer(int v) {
    const auto r = std::to_chars(p_, end_, v);
    if (r.ec != std::errc{}) { overflow_ = true; return; }
    p_ = r.ptr;
  }

  EncodeResult result() const {
    if (overflow_) return {0, false, "output buffer too small"};
    return {static_cast<std::size_t>(p_ - begin_), true, {}};
  }

 private:
  char* begin_;
  char* p_;
  char* end_;
  bool overflow_ = false;
};

EncodeResult reject(std::string_view why) { return {0, false, why}; }

bool in_range(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

bool say_char_ok(char c) {
  if ((c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z')) return true;
  switch (c) {
    case '(': case ')': case '.': case '+': case '*': case '/': case '?':
    case '<': case '>': case '_': case ' ': case '-':
      return true;
    default:
      return false;
  }
}

bool name_char_ok(char c) {
  return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == '+' ||
         c == '-';
}

/// 1..15 characters of [A-Za-z0-9_+-] (docs/protocol.md §2.1).
bool team_name_ok(std::string_view team) {
  if (team.empty() || team.size() > 15) return false;
  for (char c : team)
    if (!name_char_ok(c)) return false;
  return true;
}

/// Checks a leg of a bipedal dash; returns an error text or empty.
std::string_view check_leg(const LegCommand& leg, const CommandLimits& l) {
  if (!in_range(leg.power, l.min_dash_power, l.max_dash_power)) return "dash: leg power out of range";
  if (!in_range(leg.dir, l.min_dash_angle, l.max_dash_angle)) return "dash: leg direction out of range";
  return {};
}

std::string_view write_bipedal(Writer& w, const BipedalDash& d, const CommandLimits& l) {
  if (!d.left && !d.right) return "dash: bipedal dash without a leg";
  for (const auto* leg : {&d.left, &d.right})
    if (*leg) {
      const std::string_view err = check_leg(**leg, l);
      if (!err.empty()) return err;
    }
  w.put("(dash");
  if (d.left) { w.put(" (l "); w.number(d.left->power); w.put(' '); w.number(d.left->dir); w.put(')'); }
  if (d.right) { w.put(" (r "); w.number(d.right->power); w.put(' '); w.number(d.right->dir); w.put(')'); }
  w.put(')');
  return {};
}

/// Writes the body command; returns an error text or empty.
std::string_view write_body(Writer& w, const BodyCommand& body, const CommandLimits& l) {
  return std::visit(
      [&](const auto& cmd) -> std::string_view {
        using T = std::decay_t<decltype(cmd)>;
        if constexpr (std::is_same_v<T, std::monostate>) {
          return {};
        } else if constexpr (std::is_same_v<T, Dash>) {
          if (!in_range(cmd.power, l.min_dash_power, l.max_dash_power)) return "dash: power out of range";
          if (!in_range(cmd.dir, l.min_dash_angle, l.max_dash_angle)) return "dash: direction out of range";
          w.put("(dash ");
          w.number(cmd.power);
          if (cmd.dir != 0) { w.put(' '); w.number(cmd.dir); }  // (dash P) == (dash P 0)
          w.put(')');
          return {};
        } else if constexpr (std::is_same_v<T, BipedalDash>) {
          return write_bipedal(w, cmd, l);
        } else if constexpr (std::is_same_v<T, Turn>) {
          if (!in_range(cmd.moment, l.minmoment, l.maxmoment)) return "turn: moment out of range";
          w.put("(turn ");
          w.number(cmd.moment);
          w.put(')');
          return {};
        } else if constexpr (std::is_same_v<T, Kick>) {
          if (!in_range(cmd.power, l.minpower, l.maxpower)) return "kick: power out of range";
          if (!in_range(cmd.dir, -180.0, 180.0)) return "kick: direction out of range";
          w.put("(kick ");
          w.number(cmd.power);
          w.put(' ');
          w.number(cmd.dir);
          w.put(')');
          return {};
        } else if constexpr (std::is_same_v<T, Tackle>) {
          if (!in_range(cmd.dir, -180.0, 180.0)) return "tackle: direction out of range";
          w.put("(tackle ");
          w.number(cmd.dir);
          if (cmd.foul) w.put(*cmd.foul ? " on" : " off");
          w.put(')');
          return {};
        } else if constexpr (std::is_same_v<T, Catch>) {
          if (!in_range(cmd.dir, l.min_catch_angle, l.max_catch_angle)) return "catch: direction out of range";
          w.put("(catch ");
          w.number(cmd.dir);
          w.put(')');
          return {};
        } else if constexpr (std::is_same_v<T, Move>) {
          if (!std::isfinite(cmd.x) || !std::isfinite(cmd.y)) return "move: coordinates not finite";
          w.put("(move ");
          w.number(cmd.x);
          w.put(' ');
          w.number(cmd.y);
          w.put(')');
          return {};
        }
      },
      body);
}

std::string_view write_say(Writer& w, std::string_view msg, const CommandLimits& l) {
  if (msg.empty()) return "say: empty message";
  if (msg.size() > static_cast<std::size_t>(l.say_msg_size)) return "say: message longer than say_msg_size";
  for (char c : msg)
    if (!say_char_ok(c)) return "say: illegal character (allowed: 0-9 A-Z a-z ().+*/?<>_ -)";
  w.put("(say \"");
  w.put(msg);
  w.put("\")");
  return {};
}

EncodeResult encode_all(const CommandSet& cmds, const CommandLimits& l, std::span<char> out, bool with_done) {
  Writer w(out);
  std::string_view err = write_body(w, cmds.body, l);
  if (!err.empty()) return reject(err);
  if (cmds.leg_dash_after_kick) {
    if (!std::holds_alternative<Kick>(cmds.body) && !std::holds_alternative<Catch>(cmds.body))
      return reject("dash: a leg dash may only follow a kick or catch");
    err = write_bipedal(w, *cmds.leg_dash_after_kick, l);
    if (!err.empty()) return reject(err);
  }
  if (cmds.turn_neck) {
    if (!in_range(cmds.turn_neck->moment, l.minneckmoment, l.maxneckmoment))
      return reject("turn_neck: moment out of range");
    w.put("(turn_neck ");
    w.number(cmds.turn_neck->moment);
    w.put(')');
  }
  if (cmds.change_view) {
    const ViewWidth width = cmds.change_view->width;
    if (width != ViewWidth::Narrow && width != ViewWidth::Normal && width != ViewWidth::Wide)
      return reject("change_view: bad width");
    w.put("(change_view ");
    w.put(view_width_name(width));
    if (cmds.change_view->quality) w.put(*cmds.change_view->quality == ViewQuality::High ? " high" : " low");
    w.put(')');
  }
  if (cmds.change_focus) {
    if (!std::isfinite(cmds.change_focus->ddist) || !std::isfinite(cmds.change_focus->ddir))
      return reject("change_focus: arguments not finite");
    w.put("(change_focus ");
    w.number(cmds.change_focus->ddist);
    w.put(' ');
    w.number(cmds.change_focus->ddir);
    w.put(')');
  }
  if (const auto* p = std::get_if<PointTo>(&cmds.arm)) {
    if (!(std::isfinite(p->dist) && p->dist >= 0)) return reject("pointto: bad distance");
    if (!in_range(p->dir, -180.0, 180.0)) return reject("pointto: direction out of range");
    w.put("(pointto ");
    w.number(p->dist);
    w.put(' ');
    w.number(p->dir);
    w.put(')');
  } else if (std::holds_alternative<PointToOff>(cmds.arm)) {
    w.put("(pointto off)");
  }
  if (const auto* a = std::get_if<AttentionTo>(&cmds.attention)) {
    if (a->unum < 1 || a->unum > 11) return reject("attentionto: uniform number out of range");
    w.put(a->our_team ? "(attentionto our " : "(attentionto opp ");
    w.integer(a->unum);
    w.put(')');
  } else if (std::holds_alternative<AttentionToOff>(cmds.attention)) {
    w.put("(attentionto off)");
  }
  if (with_done) w.put("(done)");
  // say goes last: the server's unquoted form swallows the rest of the datagram.
  if (cmds.say) {
    err = write_say(w, cmds.say->message.view(), l);
    if (!err.empty()) return reject(err);
  }
  return w.result();
}

}  // namespace

EncodeResult encode_commands(const CommandSet& cmds, const CommandLimits& limits, std::span<char> out) {
  return encode_all(cmds, limits, out, false);
}

EncodeResult encode_commands(const CommandSet& cmds, const CommandLimits& limits, std::span<char> out,
                             bool with_done) {
  return encode_all(cmds, limits, out, with_done);
}

EncodeResult encode_init(std::string_view team, double version, bool goalie, std::span<char> out) {
  if (!team_name_ok(team)) return reject("init: team name must be 1-15 characters of A-Z a-z 0-9 _ + -");
  if (!(std::isfinite(version) && version > 0)) return reject("init: bad protocol version");
  Writer w(out);
  w.put("(init ");
  w.put(team);
  w.put(" (version ");
  w.number(version);
  w.put(goalie ? ") (goalie))" : "))");
  return w.result();
}

EncodeResult encode_reconnect(std::string_view team, int unum, std::span<char> out) {
  if (!team_name_ok(team)) return reject("reconnect: team name must be 1-15 characters of A-Z a-z 0-9 _ + -");
  if (unum < 1 || unum > 11) return reject("reconnect: uniform number out of range");
  Writer w(out);
  w.put("(reconnect ");
  w.put(team);
  w.put(' ');
  w.integer(unum);
  w.put(')');
  return w.result();
}

EncodeResult encode_coach_init(std::string_view team, double version, std::span<char> out) {
  return encode_init(team, version, false, out);
}

EncodeResult encode_trainer_init(double version, std::span<char> out) {
  if (!(std::isfinite(version) && version > 0)) return reject("init: bad protocol version");
  Writer w(out);
  w.put("(init (version ");
  w.number(version);
  w.put("))");
  return w.result();
}

EncodeResult encode_bye(std::span<char> out) {
  Writer w(out);
  w.put("(bye)");
  return w.result();
}

EncodeResult encode_done(std::span<char> out) {
  Writer w(out);
  w.put("(done)");
  return w.result();
}

EncodeResult encode_synch_see(std::span<char> out) {
  Writer w(out);
  w.put("(synch_see)");
  return w.result();
}

EncodeResult encode_compression(int level, std::span<char> out) {
  if (level < 0 || level > 9) return reject("compression: level must be 0-9");
  Writer w(out);
  w.put("(compression ");
  w.integer(level);
  w.put(')');
  return w.result();
}

EncodeResult encode_ear(bool on, std::string_view team, std::string_view mode, std::span<char> out) {
  if (!team.empty() && team.size() > 15) return reject("ear: team name too long");
  for (char c : team)
    if (!name_char_ok(c)) return reject("ear: bad team name");
  if (!mode.empty() && mode != "partial" && mode != "complete" && mode != "p" && mode != "c")
    return reject("ear: mode must be partial or complete");
  Writer w(out);
  w.put(on ? "(ear (on" : "(ear (off");
  if (!team.empty()) { w.put(' '); w.put(team); }
  if (!mode.empty()) { w.put(' '); w.put(mode); }
  w.put("))");
  return w.result();
}

}  // namespace fullback::protocol
