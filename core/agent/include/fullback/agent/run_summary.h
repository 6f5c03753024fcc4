#pragma once
// What one player run did, and the single summary line every fullback-player prints at exit.
#include <string>
#include <string_view>

namespace fullback::agent {

enum ExitCode : int {
  kExitOk = 0,
  kExitUsage = 1,
  kExitSocket = 2,
  kExitNoInitReply = 3,
  kExitInitRefused = 4,
  kExitServerLost = 5,
  kExitBadConfig = 6,
};

struct RunSummary {
  int cycles = 0;           ///< decisions sent (one per cycle played)
  int missed = 0;           ///< cycles without a decision, or skipped
  int late = 0;             ///< decisions sent too late for their cycle
  int lost_commands = 0;    ///< commands the server's counters never showed
  int errors = 0;           ///< (error ...) replies received
  int parse_failures = 0;   ///< datagrams that did not decode
  double latency_p50_ms = 0;  ///< command latency after the cycle's sense_body (latency_histogram.h)
  double latency_p99_ms = 0;
};

/// "fullback-player <team> <who>: cycles=.. missed=.. late=.. lost_commands=.. errors=.. parse_failures=..
/// latency_p50_ms=.. latency_p99_ms=..";
/// `who` is the uniform number, "coach", or "?" when never connected.
std::string format_summary(std::string_view team, std::string_view who, const RunSummary& s);

/// A clear text for an init/reconnect (error ...) reply, and the exit code for it.
struct InitFailure {
  std::string message;
  int exit_code = kExitInitRefused;
};
InitFailure describe_init_error(std::string_view what, std::string_view team);

}  // namespace fullback::agent
