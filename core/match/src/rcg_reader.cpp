#include <fullback/match/rcg_reader.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

namespace fullback::match {

namespace {

/// A cursor over one line: small checked steps, each false on anything unexpected.
class Cursor {
 public:
  explicit Cursor(std::string_view s) : s_(s) {}

  void skip_spaces() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t')) ++i_;
  }
  bool at_end() {
    skip_spaces();
    return i_ >= s_.size();
  }
  char peek() {
    skip_spaces();
    return i_ < s_.size() ? s_[i_] : '\0';
  }
  bool expect(char c) {
    if (peek() != c) return false;
    ++i_;
    return true;
  }
  bool expect(std::string_view word) {
    skip_spaces();
    if (s_.substr(i_, word.size()) != word) return false;
    i_ += word.size();
    return true;
  }
  /// A token up to a space or parenthesis.
  bool token(std::string_view& out) {
    skip_spaces();
    const std::size_t b = i_;
    while (i_ < s_.size() && s_[i_] != ' ' && s_[i_] != '\t' && s_[i_] != '(' && s_[i_] != ')') ++i_;
    out = s_.substr(b, i_ - b);
    return i_ > b;
  }
  bool number(double& v) {
    std::string_view t;
    if (!token(t)) return false;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    return r.ec == std::errc{} && r.ptr == t.data() + t.size() && std::isfinite(v);
  }
  bool integer(int& v) {
    std::string_view t;
    if (!token(t)) return false;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    return r.ec == std::errc{} && r.ptr == t.data() + t.size();
  }
  /// "0" or "0x<hex>", as the monitor state is written.
  bool state(unsigned& v) {
    std::string_view t;
    if (!token(t)) return false;
    int base = 10;
    if (t.size() > 2 && t[0] == '0' && (t[1] == 'x' || t[1] == 'X')) {
      t.remove_prefix(2);
      base = 16;
    }
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v, base);
    return r.ec == std::errc{} && r.ptr == t.data() + t.size();
  }
  /// Skips one balanced (...) group starting at the cursor.
  bool skip_group() {
    if (!expect('(')) return false;
    int depth = 1;
    bool quoted = false;
    while (i_ < s_.size() && depth > 0) {
      const char c = s_[i_++];
      if (c == '"') quoted = !quoted;
      else if (!quoted && c == '(') ++depth;
      else if (!quoted && c == ')') --depth;
    }
    return depth == 0;
  }

 private:
  std::string_view s_;
  std::size_t i_ = 0;
};

/// The number after "(name " anywhere in a parameter line; false when absent or malformed.
bool find_param(std::string_view line, std::string_view name, double& v) {
  std::size_t at = 0;
  while ((at = line.find(name, at)) != std::string_view::npos) {
    const std::size_t end = at + name.size();
    if (at > 0 && line[at - 1] == '(' && end < line.size() && line[end] == ' ') {
      Cursor c(line.substr(end));
      return c.number(v);
    }
    at = end;
  }
  return false;
}

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }

}  // namespace

bool RcgParser::feed_line(std::string_view line) {
  ++stats_.lines;
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  bool ok = false;
  if (rejected_) {
    ok = false;
  } else if (stats_.version == 0) {
    if (line.empty()) return true;
    if (line == "ULG6") stats_.version = 6;
    else if (line == "ULG5") stats_.version = 5;
    ok = stats_.version != 0;
    rejected_ = !ok;
  } else if (line.empty()) {
    return true;
  } else if (starts_with(line, "(show ")) {
    ok = parse_show(line);
    if (ok) ++stats_.shows;
  } else if (starts_with(line, "(playmode ")) {
    ok = parse_playmode(line);
  } else if (starts_with(line, "(team ")) {
    ok = parse_team(line);
  } else if (starts_with(line, "(msg ") || starts_with(line, "(player_param ")) {
    ok = line.back() == ')';  // not needed; a cut-off one still counts as skipped
  } else if (starts_with(line, "(server_param ")) {
    ok = parse_server_param(line);
  } else if (starts_with(line, "(player_type ")) {
    ok = parse_player_type(line);
  }
  if (!ok) ++stats_.skipped;
  return ok;
}

bool RcgParser::parse_server_param(std::string_view line) {
  if (line.back() != ')') return false;
  RcgParams p;
  find_param(line, "ball_decay", p.ball_decay);
  find_param(line, "ball_rand", p.ball_rand);
  find_param(line, "ball_size", p.ball_size);
  find_param(line, "goal_width", p.goal_width);
  find_param(line, "player_size", p.player_size);
  find_param(line, "kickable_margin", p.kickable_margin);
  // A decay outside (0,1) would make every free-path sum meaningless.
  if (!(p.ball_decay > 0 && p.ball_decay < 1) || !(p.goal_width > 0)) return false;
  params_ = p;
  handler_.on_server_param(params_);
  return true;
}

bool RcgParser::parse_player_type(std::string_view line) {
  if (line.back() != ')') return false;
  double id = -1;
  RcgPlayerType t{params_.player_size, params_.kickable_margin};
  if (!find_param(line, "id", id) || id < 0 || id > 1000) return false;
  find_param(line, "player_size", t.player_size);
  find_param(line, "kickable_margin", t.kickable_margin);
  find_param(line, "player_speed_max", t.player_speed_max);
  find_param(line, "stamina_inc_max", t.stamina_inc_max);
  handler_.on_player_type(static_cast<int>(id), t);
  return true;
}

bool RcgParser::parse_playmode(std::string_view line) {
  Cursor c(line);
  int time = 0;
  std::string_view mode;
  if (!c.expect("(playmode") || !c.integer(time) || !c.token(mode) || !c.expect(')') || !c.at_end()) return false;
  handler_.on_playmode(time, mode);
  return true;
}

bool RcgParser::parse_team(std::string_view line) {
  Cursor c(line);
  int time = 0, sl = 0, sr = 0;
  std::string_view l, r;
  if (!c.expect("(team") || !c.integer(time) || !c.token(l) || !c.token(r) || !c.integer(sl) || !c.integer(sr))
    return false;
  // ULG6 may add penalty-shootout counts after the scores; they are not needed here.
  while (c.peek() != ')' && !c.at_end()) {
    std::string_view extra;
    if (!c.token(extra)) return false;
  }
  if (!c.expect(')') || !c.at_end()) return false;
  handler_.on_team(time, l, r, sl, sr);
  return true;
}

bool RcgParser::parse_show(std::string_view line) {
  Cursor c(line);
  RcgShow& s = show_;
  for (RcgPlayer& p : s.players) p.present = false;
  if (!c.expect("(show") || !c.integer(s.time)) return false;
  if (!c.expect('(') || !c.expect("(b)") || !c.number(s.ball_x) || !c.number(s.ball_y) || !c.number(s.ball_vx) ||
      !c.number(s.ball_vy) || !c.expect(')'))
    return false;
  while (c.peek() == '(') {
    c.expect('(');
    std::string_view side_tok;
    int unum = 0;
    if (!c.expect('(') || !c.token(side_tok) || !c.integer(unum) || !c.expect(')')) return false;
    if ((side_tok != "l" && side_tok != "r") || unum < 1 || unum > 11) return false;
    RcgPlayer& p = s.players[RcgShow::slot(side_tok == "l" ? RcgSide::Left : RcgSide::Right, unum)];
    p.view_width = 0;
    p.view_low = false;
    p.stamina = -1;
    if (!c.integer(p.type) || !c.state(p.state) || !c.number(p.x) || !c.number(p.y) || !c.number(p.vx) ||
        !c.number(p.vy) || !c.number(p.body) || !c.number(p.neck))
      return false;
    if (c.peek() != '(') {  // the point-to target, only while the arm points
      double px = 0, py = 0;
      if (!c.number(px) || !c.number(py)) return false;
    }
    bool counts = false;
    while (c.peek() == '(') {
      Cursor look = c;
      std::string_view name;
      look.expect('(');
      if (!look.token(name)) return false;
      if (name == "c") {
        c = look;
        int n[9] = {};
        for (int& v : n)
          if (!c.integer(v)) return false;
        while (c.peek() != ')' && !c.at_end()) {  // pointto, attentionto, change_focus, ...
          int more = 0;
          if (!c.integer(more)) return false;
        }
        if (!c.expect(')')) return false;
        p.kick_count = n[0];
        p.tackle_count = n[8];
        counts = true;
      } else if (name == "v") {  // (v h 90): view quality and width
        c = look;
        std::string_view quality;
        if (!c.token(quality) || !c.number(p.view_width) || !c.expect(')')) return false;
        p.view_low = quality == "l";
      } else if (name == "s") {  // (s stamina effort recovery [capacity])
        c = look;
        if (!c.number(p.stamina)) return false;
        while (c.peek() != ')' && !c.at_end()) {
          double more = 0;
          if (!c.number(more)) return false;
        }
        if (!c.expect(')')) return false;
      } else if (!c.skip_group()) {  // (fp ...), (f side unum)
        return false;
      }
    }
    if (!counts || !c.expect(')')) return false;
    p.present = true;
  }
  if (!c.expect(')') || !c.at_end()) return false;
  handler_.on_show(s);
  return true;
}

namespace {

/// Splits a byte stream into lines for a parser; lines over kMaxLine are dropped and counted.
class LineSplitter {
 public:
  explicit LineSplitter(RcgParser& parser) : parser_(parser) { line_.reserve(1 << 16); }

  void feed(std::string_view chunk) {
    while (!chunk.empty()) {
      const std::size_t nl = chunk.find('\n');
      const std::string_view part = chunk.substr(0, nl);
      if (!too_long_) {
        if (line_.size() + part.size() > RcgParser::kMaxLine) {
          too_long_ = true;
          line_.clear();
        } else if (nl != std::string_view::npos && line_.empty()) {
          parser_.feed_line(part);  // the whole line is in the chunk: no copy
        } else {
          line_.append(part);
        }
      }
      if (nl == std::string_view::npos) return;
      end_line();
      chunk.remove_prefix(nl + 1);
    }
  }
  /// Flushes a last line without a newline (a log cut off mid-write).
  void finish() {
    if (!line_.empty() || too_long_) end_line();
  }

 private:
  void end_line() {
    if (too_long_) parser_.skip_line();
    else if (!line_.empty()) parser_.feed_line(line_);
    line_.clear();
    too_long_ = false;
  }

  RcgParser& parser_;
  std::string line_;
  bool too_long_ = false;
};

RcgReadResult finish_result(const RcgParser& parser, std::string_view what) {
  RcgReadResult r;
  r.stats = parser.stats();
  r.ok = parser.header_ok();
  if (!r.ok) r.error = std::string(what) + ": not a text game log (no ULG5/ULG6 header)";
  return r;
}

}  // namespace

RcgReadResult read_rcg(const std::string& path, RcgHandler& handler) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) {
    RcgReadResult r;
    r.error = path + ": cannot open game log";
    return r;
  }
  RcgParser parser(handler);
  LineSplitter split(parser);
  std::vector<char> buf(1 << 16);
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), f.get())) > 0) {
    split.feed(std::string_view(buf.data(), n));
    if (parser.rejected()) break;  // e.g. a gzipped or binary log
  }
  split.finish();
  RcgReadResult r = finish_result(parser, path);
  if (r.ok && std::ferror(f.get())) {
    r.ok = false;
    r.error = path + ": read error";
  }
  return r;
}

RcgReadResult read_rcg_text(std::string_view text, RcgHandler& handler) {
  RcgParser parser(handler);
  LineSplitter split(parser);
  split.feed(text);
  split.finish();
  return finish_result(parser, "game log text");
}

}  // namespace fullback::match
