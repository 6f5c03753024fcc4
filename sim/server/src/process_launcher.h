#pragma once
// Starts server::team_l_start / team_r_start commands in the background, as rcssserver does
// (`/bin/sh -c COMMAND`), and reaps those that ended when the server stops.
#include <sys/types.h>

#include <string>
#include <vector>

namespace fullback::sim::server {

class ProcessLauncher {
 public:
  /// False if the shell could not be started.
  bool start(const std::string& command);
  /// Collects the exit status of started commands that have ended (never waits).
  void reap_finished();

 private:
  std::vector<pid_t> started_;
};

}  // namespace fullback::sim::server
