#include "match_outputs.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "json_reader.h"

namespace fullback::integration {
namespace {

/// Calls f(line) for every line of text.
template <class F>
void for_each_line(std::string_view text, F&& f) {
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    f(text.substr(0, nl));
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
  }
}

/// The value of " key=" in a line, as text up to the next space; false when absent.
bool field(std::string_view line, std::string_view key, std::string_view& value) {
  std::size_t at = 0;
  while ((at = line.find(key, at)) != std::string_view::npos) {
    const bool starts_word = at == 0 || line[at - 1] == ' ';
    const std::size_t eq = at + key.size();
    if (starts_word && eq < line.size() && line[eq] == '=') {
      const std::size_t end = line.find(' ', eq + 1);
      value = line.substr(eq + 1, end == std::string_view::npos ? std::string_view::npos : end - eq - 1);
      return true;
    }
    at = eq;
  }
  return false;
}

template <class T>
bool field_number(std::string_view line, std::string_view key, T& out) {
  std::string_view v;
  if (!field(line, key, v)) return false;
  if constexpr (std::is_floating_point_v<T>) {
    out = std::strtod(std::string(v).c_str(), nullptr);
    return true;
  } else {
    const auto r = std::from_chars(v.data(), v.data() + v.size(), out);
    return r.ec == std::errc{} && r.ptr == v.data() + v.size();
  }
}

bool read_summary(std::string_view line, PlayerSummary& s) {
  constexpr std::string_view kPrefix = "fullback-player ";
  if (!line.starts_with(kPrefix)) return false;
  const std::size_t colon = line.find(": cycles=");
  if (colon == std::string_view::npos) return false;
  const std::string_view names = line.substr(kPrefix.size(), colon - kPrefix.size());
  const std::size_t space = names.rfind(' ');
  if (space == std::string_view::npos) return false;
  s.team = std::string(names.substr(0, space));
  s.who = std::string(names.substr(space + 1));
  return field_number(line, "cycles", s.cycles) && field_number(line, "missed", s.missed) &&
         field_number(line, "late", s.late) && field_number(line, "lost_commands", s.lost_commands) &&
         field_number(line, "errors", s.errors) && field_number(line, "parse_failures", s.parse_failures);
}

bool read_slot_stats(std::string_view line, SlotStats& s) {
  // [plugin] player N <slot> slot: calls=...
  constexpr std::string_view kPrefix = "[plugin] player ";
  if (!line.starts_with(kPrefix) || line.find(" slot: calls=") == std::string_view::npos) return false;
  std::string_view rest = line.substr(kPrefix.size());
  const auto r = std::from_chars(rest.data(), rest.data() + rest.size(), s.unum);
  if (r.ec != std::errc{}) return false;
  rest = rest.substr(static_cast<std::size_t>(r.ptr - rest.data()));
  if (!rest.starts_with(' ')) return false;
  rest.remove_prefix(1);
  s.slot = std::string(rest.substr(0, rest.find(' ')));
  return field_number(line, "calls", s.calls) && field_number(line, "exceptions", s.exceptions) &&
         field_number(line, "overruns", s.overruns) && field_number(line, "fallbacks", s.fallbacks) &&
         field_number(line, "fwm_missing", s.fwm_missing) && field_number(line, "max_ms", s.max_ms);
}

bool is_problem(std::string_view line) {
  // Sanitizer reports: the CI runs these matches under ASan + UBSan too.
  if (line.find("runtime error:") != std::string_view::npos || line.find("Sanitizer") != std::string_view::npos)
    return true;
  if (line.starts_with("fullback-team: ")) return !line.starts_with("fullback-team: started player ");
  if (line.starts_with("fullback-player ")) return true;  // warnings and errors (summaries are read first)
  if (!line.starts_with("[plugin] ")) return false;
  return line.find(" runs role '") == std::string_view::npos;  // the role line is news, not trouble
}

/// Reads numbers separated by spaces from `s` at `i`; false when there is none.
bool next_number(std::string_view s, std::size_t& i, double& v) {
  while (i < s.size() && s[i] == ' ') ++i;
  const std::size_t b = i;
  while (i < s.size() && s[i] != ' ' && s[i] != ')' && s[i] != '(') ++i;
  if (i == b) return false;
  const std::string tok(s.substr(b, i - b));
  char* end = nullptr;
  v = std::strtod(tok.c_str(), &end);
  return end == tok.c_str() + tok.size();
}

}  // namespace

ConsoleReport read_console(std::string_view text) {
  ConsoleReport r;
  for_each_line(text, [&](std::string_view line) {
    PlayerSummary s;
    SlotStats st;
    if (read_summary(line, s)) r.summaries.push_back(std::move(s));
    else if (read_slot_stats(line, st)) r.slots.push_back(std::move(st));
    else if (is_problem(line)) r.problems.emplace_back(line);
  });
  return r;
}

SimResult read_sim_result(std::string_view text) {
  using sim::test::Json;
  const Json j = Json::parse(text);
  if (!j.is_object() || !j.has("end_reason") || !j.has("cycles") || !j.has("disconnects"))
    throw std::runtime_error("not a fullback-sim result: no end_reason, cycles or disconnects");
  SimResult r;
  r.team_l = j["teams"]["left"].text();
  r.team_r = j["teams"]["right"].text();
  r.score_l = static_cast<int>(j["score"]["left"].number());
  r.score_r = static_cast<int>(j["score"]["right"].number());
  r.cycles = static_cast<int>(j["cycles"].number());
  r.steps = static_cast<int>(j["steps"].number());
  r.missed_cycles = static_cast<int>(j["missed_cycles"].number());
  r.end_reason = j["end_reason"].text();
  r.disconnects = static_cast<int>(j["disconnects"].size());
  for (const Json& d : j["disconnects"].array()) r.disconnects_during_game += d["during_game"].boolean();
  return r;
}

GameLogSummary read_game_log(std::string_view text) {
  GameLogSummary g;
  bool have_ball = false;
  double last_x = 0, last_y = 0;
  for_each_line(text, [&](std::string_view line) {
    if (line.starts_with("(playmode ") && line.find(" time_over)") != std::string_view::npos) g.time_over = true;
    if (!line.starts_with("(show ")) return;
    ++g.shows;
    std::size_t i = 6;
    double t = 0;
    if (next_number(line, i, t)) g.last_time = static_cast<int>(t);
    const std::size_t b = line.find("((b) ");
    double x = 0, y = 0;
    i = b + 5;
    if (b != std::string_view::npos && next_number(line, i, x) && next_number(line, i, y)) {
      g.ball_max_dist = std::max(g.ball_max_dist, std::hypot(x, y));
      if (have_ball) g.ball_path += std::hypot(x - last_x, y - last_y);
      have_ball = true;
      last_x = x;
      last_y = y;
    }
    // Players: ((l 3) TYPE STATE ...) — STATE 0 is an empty slot; (c KICK ...) counts commands.
    int left = 0, right = 0, kicks = 0;
    for (std::size_t at = line.find("((", b + 1); at != std::string_view::npos; at = line.find("((", at + 2)) {
      const char side = line[at + 2];
      if (side != 'l' && side != 'r') continue;
      std::size_t k = line.find(')', at);
      double type = 0, state = 0;
      if (k == std::string_view::npos) break;
      ++k;
      if (!next_number(line, k, type)) continue;
      while (k < line.size() && line[k] == ' ') ++k;
      const std::size_t sb = k;
      while (k < line.size() && line[k] != ' ') ++k;
      state = static_cast<double>(std::strtol(std::string(line.substr(sb, k - sb)).c_str(), nullptr, 0));
      if (state != 0) ++(side == 'l' ? left : right);
      const std::size_t c = line.find("(c ", k);
      std::size_t ci = c + 3;
      double count = 0;
      if (c != std::string_view::npos && next_number(line, ci, count)) kicks += static_cast<int>(count);
    }
    g.left_players = std::max(g.left_players, left);
    g.right_players = std::max(g.right_players, right);
    g.kicks = std::max(g.kicks, kicks);
  });
  return g;
}

}  // namespace fullback::integration
