#include <fullback/coach/coach_options.h>

#include <charconv>
#include <cmath>
#include <vector>

namespace fullback::coach {

namespace {

template <class T>
bool number(std::string_view s, T& out) {
  const char* end = s.data() + s.size();
  auto [p, ec] = std::from_chars(s.data(), end, out);
  return ec == std::errc{} && p == end;
}

}  // namespace

std::string coach_usage() {
  return "usage: fullback-coach [--team-config FILE] [--team NAME] [--host H] [--port P] [--version V]\n"
         "                      [--init-wait S] [--server-wait S] [--quiet]\n"
         "  The online coach: gives every player the heterogeneous type its role wants before the\n"
         "  kick-off and replaces tired players at goals and half time (the team file's [coach]).\n"
         "  --port is the server's online-coach port (default: the team file's coach_port, 6002).\n";
}

ParsedCoachOptions parse_coach_options(std::span<const std::string_view> args) {
  ParsedCoachOptions r;
  CoachOptions& o = r.options;
  const auto fail = [&](std::string msg) {
    r.outcome = ParsedCoachOptions::Outcome::Error;
    r.error = std::move(msg);
    return r;
  };
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string_view a = args[i];
    std::string_view value;
    bool has_value = false;
    if (const auto eq = a.find('='); a.starts_with("--") && eq != std::string_view::npos) {
      value = a.substr(eq + 1);
      a = a.substr(0, eq);
      has_value = true;
    }
    const auto take = [&]() -> bool {
      if (has_value) return true;
      if (i + 1 >= args.size()) return false;
      value = args[++i];
      return true;
    };
    if (a == "--help" || a == "-h") {
      r.outcome = ParsedCoachOptions::Outcome::Help;
      return r;
    }
    if (a == "--quiet") {
      o.quiet = true;
      continue;
    }
    const bool known = a == "--team-config" || a == "--team" || a == "--host" || a == "--port" || a == "--version" ||
                       a == "--init-wait" || a == "--server-wait";
    if (!known) return fail("unknown option '" + std::string(a) + "'");
    if (!take()) return fail(std::string(a) + " needs a value");
    if (a == "--team-config") {
      o.team_file = value;
    } else if (a == "--team") {
      o.team_name = value;
    } else if (a == "--host") {
      o.host = value;
    } else if (a == "--port") {
      if (!number(value, o.port) || o.port < 1 || o.port > 65535) return fail("--port must be 1..65535, got '" + std::string(value) + "'");
    } else if (a == "--version") {
      if (!number(value, o.version) || !(o.version >= 5 && o.version < 20)) return fail("--version must be 5..19, got '" + std::string(value) + "'");
    } else {
      double& dst = a == "--init-wait" ? o.init_wait_seconds : o.server_wait_seconds;
      if (!number(value, dst) || !(dst > 0 && dst <= 3600)) return fail(std::string(a) + " must be seconds in (0, 3600], got '" + std::string(value) + "'");
    }
  }
  return r;
}

}  // namespace fullback::coach
