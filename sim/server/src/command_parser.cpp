#include <fullback/sim/server/command_parser.h>

#include <charconv>
#include <cstring>

namespace fullback::sim::server {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool is_delim(char c) { return is_space(c) || c == '(' || c == ')' || c == '"'; }

/// Cursor over one datagram with the few token readers the grammar needs.
class Cursor {
 public:
  explicit Cursor(std::string_view s) : s_(s) {}
  bool at_end() { skip(); return i_ >= s_.size(); }
  void skip() { while (i_ < s_.size() && is_space(s_[i_])) ++i_; }
  bool open() { skip(); if (i_ < s_.size() && s_[i_] == '(') { ++i_; return true; } return false; }
  bool close() { skip(); if (i_ < s_.size() && s_[i_] == ')') { ++i_; return true; } return false; }
  bool peek_open() { skip(); return i_ < s_.size() && s_[i_] == '('; }
  bool peek_close() { skip(); return i_ < s_.size() && s_[i_] == ')'; }
  /// A bare word (keyword, team name or number text); empty if none.
  std::string_view word() {
    skip();
    const std::size_t b = i_;
    while (i_ < s_.size() && !is_delim(s_[i_])) ++i_;
    return s_.substr(b, i_ - b);
  }
  std::string_view peek_word() { const std::size_t save = i_; auto w = word(); i_ = save; return w; }
  bool number(double& v) {
    const std::size_t save = i_;
    auto w = word();
    if (!valid_number(w)) { i_ = save; return false; }
    auto r = std::from_chars(w.data(), w.data() + w.size(), v);
    if (r.ec != std::errc{} || r.ptr != w.data() + w.size()) {
      // from_chars rejects a leading '+'.
      if (w[0] == '+') {
        r = std::from_chars(w.data() + 1, w.data() + w.size(), v);
        if (r.ec == std::errc{} && r.ptr == w.data() + w.size()) return true;
      }
      i_ = save;
      return false;
    }
    return true;
  }
  bool integer(int& v) {
    const std::size_t save = i_;
    auto w = word();
    std::size_t k = (!w.empty() && (w[0] == '+' || w[0] == '-')) ? 1 : 0;
    if (k >= w.size()) { i_ = save; return false; }
    for (std::size_t j = k; j < w.size(); ++j)
      if (w[j] < '0' || w[j] > '9') { i_ = save; return false; }
    auto r = std::from_chars(w.data() + (w[0] == '+' ? 1 : 0), w.data() + w.size(), v);
    if (r.ec != std::errc{}) { i_ = save; return false; }
    return true;
  }
  bool keyword(std::string_view kw) {
    const std::size_t save = i_;
    if (word() == kw) return true;
    i_ = save;
    return false;
  }
  /// Quoted string without the quotes; false if there is no closing quote.
  bool quoted(std::string_view& out) {
    skip();
    if (i_ >= s_.size() || s_[i_] != '"') return false;
    const std::size_t b = i_ + 1;
    const std::size_t e = s_.find('"', b);
    if (e == std::string_view::npos) return false;
    out = s_.substr(b, e - b);
    i_ = e + 1;
    return true;
  }
  bool peek_quote() { skip(); return i_ < s_.size() && s_[i_] == '"'; }
  /// Unquoted say: the rest of the datagram up to its last ')', which closes the say.
  bool rest_until_last_close(std::string_view& out) {
    skip();
    const std::size_t e = s_.rfind(')');
    if (e == std::string_view::npos || e < i_) return false;
    std::size_t end = e;
    while (end > i_ && is_space(s_[end - 1])) --end;
    out = s_.substr(i_, end - i_);
    i_ = e + 1;
    return true;
  }

  static bool valid_number(std::string_view w) {
    std::size_t k = 0;
    if (k < w.size() && (w[k] == '+' || w[k] == '-')) ++k;
    std::size_t int_digits = 0, frac_digits = 0;
    while (k < w.size() && w[k] >= '0' && w[k] <= '9') { ++k; ++int_digits; }
    if (k < w.size() && w[k] == '.') {
      ++k;
      while (k < w.size() && w[k] >= '0' && w[k] <= '9') { ++k; ++frac_digits; }
      if (frac_digits == 0) return false;  // "5." is not accepted
    }
    if (int_digits + frac_digits == 0) return false;
    if (k < w.size() && (w[k] == 'e' || w[k] == 'E')) {
      ++k;
      if (k < w.size() && (w[k] == '+' || w[k] == '-')) ++k;
      std::size_t exp_digits = 0;
      while (k < w.size() && w[k] >= '0' && w[k] <= '9') { ++k; ++exp_digits; }
      if (exp_digits == 0) return false;
    }
    return k == w.size();
  }

 private:
  std::string_view s_;
  std::size_t i_ = 0;
};

bool team_ref_from(std::string_view w, TeamRef& t) {
  if (w.empty()) return false;
  if (w == "our") t.kind = TeamRef::Kind::Our;
  else if (w == "opp") t.kind = TeamRef::Kind::Opp;
  else if (w == "l" || w == "left") t.kind = TeamRef::Kind::Left;
  else if (w == "r" || w == "right") t.kind = TeamRef::Kind::Right;
  else {
    if (w.size() > 15) return false;
    t.kind = TeamRef::Kind::Name;
    t.name.assign(w);
  }
  return true;
}

bool leg(Cursor& c, LegCommand& l) { return c.number(l.power) && c.number(l.dir) && c.close(); }

/// (dash POWER [DIR]) or the bipedal (dash (l POWER DIR) (r POWER DIR)).
bool parse_dash(Cursor& c, ClientCommand& cmd) {
  if (c.peek_open()) {
    BipedalDash bd;
    for (int n = 0; n < 2 && c.open(); ++n) {
      auto side = c.word();
      LegCommand l;
      if (!leg(c, l)) return false;
      if (side == "l" && !bd.left) bd.left = l;
      else if (side == "r" && !bd.right) bd.right = l;
      else return false;
    }
    if (!c.close()) return false;
    cmd = bd;
    return true;
  }
  Dash d;
  if (!c.number(d.power)) return false;
  if (!c.peek_close() && !c.number(d.dir)) return false;
  if (!c.close()) return false;
  cmd = d;
  return true;
}

/// (tackle DIR [on|off]): the optional word says whether to foul.
bool parse_tackle(Cursor& c, ClientCommand& cmd) {
  Tackle t;
  if (!c.number(t.dir)) return false;
  if (!c.peek_close()) {
    auto w = c.word();
    if (w == "on" || w == "true") t.foul = true;
    else if (w == "off" || w == "false") t.foul = false;
    else return false;
  }
  if (!c.close()) return false;
  cmd = t;
  return true;
}

bool parse_change_view(Cursor& c, ClientCommand& cmd) {
  ChangeView v;
  auto w = parse_view_width(c.word());
  if (!w) return false;
  v.width = *w;
  if (!c.peek_close()) {
    auto q = c.word();
    if (q == "high") v.quality = ViewQuality::High;
    else if (q == "low") v.quality = ViewQuality::Low;
    else return false;
  }
  if (!c.close()) return false;
  cmd = v;
  return true;
}

/// (say "MSG") or (say MSG); a message over say_msg_size is dropped, not illegal.
bool parse_say(Cursor& c, const CommandParserOptions& opts, ClientCommand& cmd, bool& dropped) {
  std::string_view msg;
  if (c.peek_quote()) {
    if (!c.quoted(msg) || !c.close()) return false;
  } else if (!c.rest_until_last_close(msg)) {
    return false;
  }
  if (msg.empty()) return false;
  for (char ch : msg) if (!is_say_char(ch)) return false;
  if (static_cast<int>(msg.size()) > opts.say_msg_size) { dropped = true; return true; }
  Say s;
  s.message.assign(msg);
  cmd = s;
  return true;
}

/// (ear (on|off [TEAM] [partial|complete])).
bool parse_ear(Cursor& c, ClientCommand& cmd) {
  if (!c.open()) return false;
  EarCmd e;
  auto onoff = c.word();
  if (onoff == "on") e.on = true;
  else if (onoff == "off") e.on = false;
  else return false;
  auto is_mode = [](std::string_view w) { return w == "partial" || w == "complete" || w == "p" || w == "c"; };
  auto apply_mode = [&e](std::string_view w) {
    const bool partial = (w == "partial" || w == "p");
    e.partial = partial;
    e.complete = !partial;
  };
  if (!c.peek_close()) {
    auto w = c.word();
    if (w.empty()) return false;
    if (is_mode(w)) {
      apply_mode(w);
    } else {
      if (!team_ref_from(w, e.team)) return false;
      if (!c.peek_close()) {
        auto m = c.word();
        if (!is_mode(m)) return false;
        apply_mode(m);
      }
    }
  }
  if (!c.close() || !c.close()) return false;
  cmd = e;
  return true;
}

/// Parses the arguments and closing ')' of one command whose keyword was read.
bool parse_body(std::string_view kw, Cursor& c, const CommandParserOptions& opts, ClientCommand& cmd,
                bool& dropped) {
  if (kw == "dash") return parse_dash(c, cmd);
  if (kw == "turn") { Turn t; if (!c.number(t.moment) || !c.close()) return false; cmd = t; return true; }
  if (kw == "turn_neck") { TurnNeck t; if (!c.number(t.moment) || !c.close()) return false; cmd = t; return true; }
  if (kw == "kick") { Kick k; if (!c.number(k.power) || !c.number(k.dir) || !c.close()) return false; cmd = k; return true; }
  if (kw == "long_kick") { LongKick k; if (!c.number(k.power) || !c.number(k.dir) || !c.close()) return false; cmd = k; return true; }
  if (kw == "catch") { Catch k; if (!c.number(k.dir) || !c.close()) return false; cmd = k; return true; }
  if (kw == "move") { Move m; if (!c.number(m.x) || !c.number(m.y) || !c.close()) return false; cmd = m; return true; }
  if (kw == "tackle") return parse_tackle(c, cmd);
  if (kw == "change_view") return parse_change_view(c, cmd);
  if (kw == "change_focus") {
    ChangeFocus f;
    if (!c.number(f.ddist) || !c.number(f.ddir) || !c.close()) return false;
    cmd = f;
    return true;
  }
  if (kw == "say") return parse_say(c, opts, cmd, dropped);
  if (kw == "pointto") {
    if (c.keyword("off")) { if (!c.close()) return false; cmd = PointToOff{}; return true; }
    PointTo p;
    if (!c.number(p.dist) || !c.number(p.dir) || !c.close()) return false;
    cmd = p;
    return true;
  }
  if (kw == "attentionto") {
    if (c.keyword("off")) { if (!c.close()) return false; cmd = AttentionToOff{}; return true; }
    AttentionToCmd a;
    if (!team_ref_from(c.word(), a.team) || !c.integer(a.unum) || !c.close()) return false;
    cmd = a;
    return true;
  }
  if (kw == "ear") return parse_ear(c, cmd);
  if (kw == "clang") {
    ClangVer v;
    if (!c.open() || !c.keyword("ver") || !c.integer(v.min) || !c.integer(v.max) || !c.close() || !c.close()) return false;
    cmd = v;
    return true;
  }
  if (kw == "compression") {
    CompressionReq r;
    if (!c.integer(r.level) || !c.close()) return false;
    cmd = r;
    return true;
  }
  auto no_args = [&c, &cmd](auto v) { if (!c.close()) return false; cmd = v; return true; };
  if (kw == "sense_body") return no_args(SenseBodyReq{});
  if (kw == "score") return no_args(ScoreReq{});
  if (kw == "synch_see") return no_args(SynchSeeReq{});
  if (kw == "gaussian_see") return no_args(GaussianSeeReq{});
  if (kw == "done") return no_args(DoneCmd{});
  if (kw == "bye") return no_args(ByeCmd{});
  return false;
}

}  // namespace

bool is_say_char(char c) {
  if ((c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z')) return true;
  return std::strchr("().+*/?<>_ -", c) != nullptr && c != '\0';
}

void parse_player_datagram(std::string_view datagram, const CommandParserOptions& opts, ParsedDatagram& out) {
  out.clear();
  const std::size_t nul = datagram.find('\0');
  if (nul == std::string_view::npos) out.not_null_terminated = true;
  else datagram = datagram.substr(0, nul);
  Cursor c(datagram);
  while (!c.at_end()) {
    if (!c.open()) { out.illegal = true; return; }
    auto kw = c.word();
    ClientCommand cmd;
    bool dropped = false;
    if (kw.empty() || !parse_body(kw, c, opts, cmd, dropped)) { out.illegal = true; return; }
    if (dropped) { out.say_too_long = true; continue; }
    if (out.count >= ParsedDatagram::kMaxCommands) { out.illegal = true; return; }
    out.commands[out.count++] = cmd;
  }
}

}  // namespace fullback::sim::server
