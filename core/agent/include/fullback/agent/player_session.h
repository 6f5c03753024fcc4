#pragma once
// One player's connection and cycle loop: init (or reconnect) with retries, the dedicated
// port, message dispatch into the world models, decision timing (synch: think -> decide ->
// commands + (done); normal: see or deadline), legal command composition, lost-command and
// missed-cycle bookkeeping, and a clean exit on time_over, server silence or a signal.
#include <memory>
#include <string>

#include <fullback/agent/decision_maker.h>
#include <fullback/agent/player_options.h>
#include <fullback/agent/run_summary.h>

namespace fullback::agent {

class PlayerSession {
 public:
  PlayerSession(const PlayerOptions& options, DecisionMaker& decision_maker);
  ~PlayerSession();
  PlayerSession(const PlayerSession&) = delete;
  PlayerSession& operator=(const PlayerSession&) = delete;

  /// Runs until the game ends; returns the exit code. Prints the summary line to stdout.
  int run();
  const RunSummary& summary() const;
  /// "7", or "?" before the server assigned a number.
  std::string who() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The minimal online coach: eye on, answers (think) with (done), leaves at time_over.
/// Prints the summary line ("... coach: ...") and returns the exit code.
int run_online_coach(const PlayerOptions& options);

}  // namespace fullback::agent
