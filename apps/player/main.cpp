// fullback-player: one RoboCup 2D player (or the online coach) on rcssserver protocol 18/19.
#include <cstdio>
#include <string>

#include <fullback/agent/player_options.h>
#include <fullback/agent/player_session.h>
#include <fullback/agent/run_summary.h>

#include "decision_maker_factory.h"

int main(int argc, char** argv) {
  using namespace fullback::agent;
  const ParsedOptions parsed = parse_player_options(argc, argv);
  if (parsed.outcome == ParsedOptions::Outcome::Help) {
    std::fputs(player_usage("fullback-player").c_str(), stdout);
    return kExitOk;
  }
  if (parsed.outcome == ParsedOptions::Outcome::Error) {
    std::fprintf(stderr, "fullback-player: %s\n", parsed.error.c_str());
    std::printf("%s\n", format_summary("?", "?", RunSummary{}).c_str());
    return kExitUsage;
  }
  const PlayerOptions& opt = parsed.options;
  if (opt.coach) return run_online_coach(opt);

  std::string error;
  auto dm = fullback::player::make_decision_maker(opt, error);
  if (!dm) {
    std::fprintf(stderr, "fullback-player %s: %s\n", opt.team.c_str(), error.c_str());
    std::printf("%s\n", format_summary(opt.team, "?", RunSummary{}).c_str());
    return kExitBadConfig;
  }
  PlayerSession session(opt, *dm);
  return session.run();
}
