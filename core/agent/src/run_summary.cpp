#include <fullback/agent/run_summary.h>

#include <cstdio>

namespace fullback::agent {

std::string format_summary(std::string_view team, std::string_view who, const RunSummary& s) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "fullback-player %.*s %.*s: cycles=%d missed=%d late=%d lost_commands=%d errors=%d parse_failures=%d"
                " latency_p50_ms=%.3f latency_p99_ms=%.3f",
                static_cast<int>(team.size()), team.data(), static_cast<int>(who.size()), who.data(), s.cycles, s.missed,
                s.late, s.lost_commands, s.errors, s.parse_failures, s.latency_p50_ms, s.latency_p99_ms);
  return buf;
}

InitFailure describe_init_error(std::string_view what, std::string_view team) {
  const std::string t(team);
  InitFailure f;
  if (what == "no_more_team") f.message = "the server already has two other teams; team '" + t + "' cannot join";
  else if (what == "no_more_player_or_goalie_or_illegal_client_version")
    f.message = "team '" + t + "' is full, already has a goalie, or the server does not support this protocol version";
  else if (what == "illegal_teamname" || what == "illegal_teamname_or_too_long_teamname")
    f.message = "the server refused the team name '" + t + "' (1..15 letters, digits, '_', '-', '+')";
  else if (what == "conflict_with_fixed_teamname") f.message = "team name '" + t + "' conflicts with the server's fixed team names";
  else if (what == "illegal_command_form") f.message = "the server did not understand the init command (bad version or option)";
  else if (what == "unknown_command") f.message = "the server did not take the message as an init";
  else if (what == "connection_failed" || what == "socket_open_failed") f.message = "the server could not open a connection for this client";
  else if (what == "cannot_reconnect_while_playon") f.message = "reconnect is refused during play_on; retry at a stoppage";
  else if (what == "no_such_team_or_player") f.message = "reconnect: team '" + t + "' has no such player";
  else if (what == "red_carded_player") f.message = "reconnect: that player was sent off (red card)";
  else if (what == "illegal_client_version") f.message = "the server does not accept this protocol version";
  else if (what == "no_such_team") f.message = "online coach: team '" + t + "' has no players on the server yet";
  else if (what == "already_have_coach") f.message = "online coach: team '" + t + "' already has a coach";
  else if (what == "illegal_coachname_or_too_long_coachname") f.message = "online coach: illegal coach name";
  else if (what == "only_init_allowed_on_init_port") f.message = "the server already knows this address; it only accepts init on the init port";
  else f.message = "the server refused the connection: " + std::string(what);
  return f;
}

}  // namespace fullback::agent
