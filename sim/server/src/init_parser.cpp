#include <fullback/sim/server/init_parser.h>

#include <charconv>

namespace fullback::sim::server {
namespace {

constexpr std::size_t kMaxTokens = 64;

std::string_view strip_nul(std::string_view s) {
  const auto nul = s.find('\0');
  return nul == std::string_view::npos ? s : s.substr(0, nul);
}

bool to_double(std::string_view w, double& v) {
  if (w.empty()) return false;
  auto r = std::from_chars(w.data() + (w[0] == '+' ? 1 : 0), w.data() + w.size(), v);
  return r.ec == std::errc{} && r.ptr == w.data() + w.size();
}
bool to_int(std::string_view w, int& v) {
  if (w.empty()) return false;
  auto r = std::from_chars(w.data() + (w[0] == '+' ? 1 : 0), w.data() + w.size(), v);
  return r.ec == std::errc{} && r.ptr == w.data() + w.size();
}

}  // namespace

bool valid_team_name(std::string_view name) {
  if (name.empty() || name.size() > 15) return false;
  for (char c : name) {
    const bool ok = (c >= '+' && c <= '_') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9');
    if (!ok || c == '(' || c == ')') return false;
  }
  return true;
}

bool tokenize_sexp(std::string_view s, std::string_view* tokens, std::size_t capacity, std::size_t& count) {
  count = 0;
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') { ++i; continue; }
    std::string_view tok;
    if (c == '(' || c == ')') {
      tok = s.substr(i, 1);
      ++i;
    } else if (c == '"') {
      const auto e = s.find('"', i + 1);
      if (e == std::string_view::npos) return false;
      tok = s.substr(i, e + 1 - i);
      i = e + 1;
    } else {
      const std::size_t b = i;
      while (i < s.size() && s[i] != ' ' && s[i] != '\t' && s[i] != '\n' && s[i] != '\r' && s[i] != '(' &&
             s[i] != ')' && s[i] != '"')
        ++i;
      tok = s.substr(b, i - b);
    }
    if (count >= capacity) return false;
    tokens[count++] = tok;
  }
  return true;
}

InitParse<PlayerInitRequest> parse_player_init(std::string_view msg) {
  InitParse<PlayerInitRequest> out;
  std::string_view t[kMaxTokens];
  std::size_t n = 0;
  if (!tokenize_sexp(strip_nul(msg), t, kMaxTokens, n) || n < 3 || t[0] != "(" || t[n - 1] != ")") {
    out.error = "unknown_command";
    return out;
  }
  PlayerInitRequest req;
  if (t[1] == "reconnect") {
    req.reconnect = true;
    if (n != 5) { out.error = "illegal_command_form"; return out; }
    if (!valid_team_name(t[2])) { out.error = "no_such_team_or_player"; return out; }
    req.team = std::string(t[2]);
    if (!to_int(t[3], req.unum)) { out.error = "illegal_command_form"; return out; }
    out.request = req;
    return out;
  }
  if (t[1] != "init" || n == 3) {  // "(init)" is answered like an unknown command
    out.error = "unknown_command";
    return out;
  }
  if (t[2] == "(" || t[2] == ")" || t[2].front() == '"') { out.error = "illegal_teamname"; return out; }
  if (!valid_team_name(t[2])) { out.error = "illegal_teamname_or_too_long_teamname"; return out; }
  req.team = std::string(t[2]);
  std::size_t i = 3;
  while (i < n - 1) {
    if (t[i] != "(" || i + 2 >= n) { out.error = "illegal_command_form"; return out; }
    if (t[i + 1] == "version" && i + 3 < n && t[i + 3] == ")") {
      if (!to_double(t[i + 2], req.version)) { out.error = "illegal_command_form"; return out; }
      i += 4;
    } else if (t[i + 1] == "goalie" && t[i + 2] == ")") {
      req.goalie = true;
      i += 3;
    } else {
      out.error = "illegal_command_form";
      return out;
    }
  }
  out.request = req;
  return out;
}

InitParse<CoachInitRequest> parse_coach_init(std::string_view msg) {
  InitParse<CoachInitRequest> out;
  std::string_view t[kMaxTokens];
  std::size_t n = 0;
  if (!tokenize_sexp(strip_nul(msg), t, kMaxTokens, n) || n < 3 || t[0] != "(" || t[n - 1] != ")" ||
      t[1] != "init") {
    out.error = "unknown_command";
    return out;
  }
  CoachInitRequest req;
  if (t[2] == "(" || !valid_team_name(t[2])) { out.error = "illegal_command_form"; return out; }
  req.team = std::string(t[2]);
  std::size_t i = 3;
  if (i < n - 1 && t[i] != "(") {
    if (!valid_team_name(t[i])) { out.error = "illegal_coachname_or_too_long_coachname"; return out; }
    req.coach_name = std::string(t[i]);
    ++i;
  }
  if (i < n - 1) {
    if (i + 5 != n || t[i] != "(" || t[i + 1] != "version" || t[i + 3] != ")" || !to_double(t[i + 2], req.version)) {
      out.error = "illegal_command_form";
      return out;
    }
  }
  out.request = req;
  return out;
}

InitParse<CoachInitRequest> parse_trainer_init(std::string_view msg) {
  InitParse<CoachInitRequest> out;
  std::string_view t[kMaxTokens];
  std::size_t n = 0;
  if (!tokenize_sexp(strip_nul(msg), t, kMaxTokens, n) || n < 3 || t[0] != "(" || t[n - 1] != ")" ||
      t[1] != "init") {
    out.error = "unknown_command";
    return out;
  }
  CoachInitRequest req;
  req.version = 3.0;
  if (n > 3) {
    if (n != 7 || t[2] != "(" || t[3] != "version" || t[5] != ")" || !to_double(t[4], req.version)) {
      out.error = "illegal_command_form";
      return out;
    }
  }
  out.request = req;
  return out;
}

}  // namespace fullback::sim::server
