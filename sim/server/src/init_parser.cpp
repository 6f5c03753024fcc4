#include <fullback/sim/server/init_parser.h>

#include <charconv>
#include <utility>

namespace fullback::sim::server {
namespace {

constexpr std::size_t kMaxTokens = 64;

std::string_view strip_nul(std::string_view s) {
  const auto nul = s.find('\0');
  return nul == std::string_view::npos ? s : s.substr(0, nul);
}

/// A whole token as a number (an optional leading '+' is allowed, as rcssserver's reader does).
template <class T>
bool to_number(std::string_view w, T& v) {
  if (w.empty()) return false;
  auto r = std::from_chars(w.data() + (w[0] == '+' ? 1 : 0), w.data() + w.size(), v);
  return r.ec == std::errc{} && r.ptr == w.data() + w.size();
}

/// The tokens of one connection message; ok when it is a whole "( ... )" of 3 tokens or more.
struct Tokens {
  std::string_view t[kMaxTokens];
  std::size_t n = 0;
  bool ok = false;

  explicit Tokens(std::string_view msg) {
    ok = tokenize_sexp(strip_nul(msg), t, kMaxTokens, n) && n >= 3 && t[0] == "(" && t[n - 1] == ")";
  }
  /// "( version V )" starting at token i, with V read into `version`.
  bool version_clause(std::size_t i, double& version) const {
    return i + 3 < n && t[i] == "(" && t[i + 1] == "version" && t[i + 3] == ")" && to_number(t[i + 2], version);
  }
  /// "(init ...)", as the coach and trainer ports expect.
  bool is_init() const { return ok && t[1] == "init"; }
};

template <class Request>
InitParse<Request> refused(std::string_view error) {
  InitParse<Request> r;
  r.error = error;
  return r;
}
template <class Request>
InitParse<Request> accepted(Request req) {
  InitParse<Request> r;
  r.request = std::move(req);
  return r;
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
  using R = PlayerInitRequest;
  const Tokens tk(msg);
  if (!tk.ok) return refused<R>("unknown_command");
  const auto& t = tk.t;
  const std::size_t n = tk.n;
  R req;
  if (t[1] == "reconnect") {
    req.reconnect = true;
    if (n != 5) return refused<R>("illegal_command_form");
    if (!valid_team_name(t[2])) return refused<R>("no_such_team_or_player");
    req.team = std::string(t[2]);
    if (!to_number(t[3], req.unum)) return refused<R>("illegal_command_form");
    return accepted(std::move(req));
  }
  if (t[1] != "init" || n == 3) return refused<R>("unknown_command");  // "(init)" is answered like an unknown command
  if (t[2] == "(" || t[2] == ")" || t[2].front() == '"') return refused<R>("illegal_teamname");
  if (!valid_team_name(t[2])) return refused<R>("illegal_teamname_or_too_long_teamname");
  req.team = std::string(t[2]);
  for (std::size_t i = 3; i < n - 1;) {
    if (tk.version_clause(i, req.version)) {
      i += 4;
    } else if (i + 2 < n && t[i] == "(" && t[i + 1] == "goalie" && t[i + 2] == ")") {
      req.goalie = true;
      i += 3;
    } else {
      return refused<R>("illegal_command_form");
    }
  }
  return accepted(std::move(req));
}

InitParse<CoachInitRequest> parse_coach_init(std::string_view msg) {
  using R = CoachInitRequest;
  const Tokens tk(msg);
  if (!tk.is_init()) return refused<R>("unknown_command");
  const auto& t = tk.t;
  const std::size_t n = tk.n;
  R req;
  if (t[2] == "(" || !valid_team_name(t[2])) return refused<R>("illegal_command_form");
  req.team = std::string(t[2]);
  std::size_t i = 3;
  if (i < n - 1 && t[i] != "(") {
    if (!valid_team_name(t[i])) return refused<R>("illegal_coachname_or_too_long_coachname");
    req.coach_name = std::string(t[i]);
    ++i;
  }
  if (i < n - 1 && (i + 5 != n || !tk.version_clause(i, req.version))) return refused<R>("illegal_command_form");
  return accepted(std::move(req));
}

InitParse<CoachInitRequest> parse_trainer_init(std::string_view msg) {
  using R = CoachInitRequest;
  const Tokens tk(msg);
  if (!tk.is_init()) return refused<R>("unknown_command");
  R req;
  req.version = 3.0;
  if (tk.n > 3 && (tk.n != 7 || !tk.version_clause(2, req.version))) return refused<R>("illegal_command_form");
  return accepted(std::move(req));
}

}  // namespace fullback::sim::server
