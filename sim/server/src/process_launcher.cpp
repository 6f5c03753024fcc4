#include "process_launcher.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fullback::sim::server {

bool ProcessLauncher::start(const std::string& command) {
  pid_t pid = -1;
  const char* argv[] = {"/bin/sh", "-c", command.c_str(), nullptr};
  if (posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char* const*>(argv), environ) != 0 || pid <= 0)
    return false;
  started_.push_back(pid);
  return true;
}

void ProcessLauncher::reap_finished() {
  for (pid_t pid : started_) waitpid(pid, nullptr, WNOHANG);
}

}  // namespace fullback::sim::server
