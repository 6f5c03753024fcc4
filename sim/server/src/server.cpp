#include <fullback/sim/server/server.h>

#include <fstream>

#include "coach_handler.h"
#include "game_output.h"
#include "player_handler.h"
#include "run_loop.h"
#include "server_core.h"
#include "trainer_handler.h"

namespace fullback::sim::server {

// The parts, wired: datagrams from the transport go to the handler of their port or client.
struct Server::Impl final : DatagramHandler {
  Impl(ServerConfig config, std::atomic<bool>& stop)
      : core(std::move(config), stop), players(core), coaches(core), trainer(core), loop(core, *this) {}

  void on_shared_port(SharedPort port, std::string_view d, const udp::endpoint& from) override {
    switch (port) {
      case SharedPort::Player: players.on_init_port(d, from); break;
      case SharedPort::Trainer: trainer.on_init_port(d, from); break;
      case SharedPort::Coach: coaches.on_init_port(d, from); break;
    }
  }

  void on_client(Client& c, std::string_view d) override {
    switch (c.kind) {
      case ClientKind::Player: players.on_message(c, d); break;
      case ClientKind::Coach: coaches.on_message(c, d); break;
      case ClientKind::Trainer: trainer.on_message(c, d); break;
    }
  }

  bool open(std::string& error) {
    const ServerParams& sp = core.server_params();
    if (!core.transport.open(core.cfg.host, sp.port, sp.coach_port, sp.olcoach_port, error)) return false;
    if (sp.game_logging) {
      core.log_path = initial_game_log_path(core.cfg, sp);
      if (!core.game_log.open(core.log_path, core.params(), core.seed_used(), error)) return false;
    }
    if (!sp.team_l_start.empty() && !core.launcher.start(sp.team_l_start))
      core.console("cannot start team command: " + sp.team_l_start);
    return true;
  }

  void run() {
    loop.run();
    if (!core.finished) core.finish(core.stop.load() ? "stopped" : "game_over");
    MatchResult& r = core.result;
    r.team_l = core.team_name[0];
    r.team_r = core.team_name[1];
    r.score_l = core.state().score[0];
    r.score_r = core.state().score[1];
    r.time = core.state().time;
    core.game_log.close();
    const ServerParams& sp = core.server_params();
    if (!core.log_path.empty() && core.cfg.game_log_file.empty() && !sp.game_log_fixed)
      core.log_path = rename_finished_log(core.log_path, sp, r);
    core.launcher.reap_finished();
    core.console("Game Over. Exiting...");
    core.console("Score: " + std::to_string(r.score_l) + " - " + std::to_string(r.score_r));
  }

  ServerCore core;
  PlayerHandler players;
  CoachHandler coaches;
  TrainerHandler trainer;
  RunLoop loop;
};

Server::Server(ServerConfig config) : impl_(std::make_unique<Impl>(std::move(config), stop_)) {}
Server::~Server() = default;

bool Server::open(std::string& error) { return impl_->open(error); }
std::uint16_t Server::player_port() const { return impl_->core.transport.port(SharedPort::Player); }
std::uint16_t Server::trainer_port() const { return impl_->core.transport.port(SharedPort::Trainer); }
std::uint16_t Server::coach_port() const { return impl_->core.transport.port(SharedPort::Coach); }
void Server::run() { impl_->run(); }
const MatchResult& Server::result() const { return impl_->core.result; }
const Simulator& Server::simulator() const { return impl_->core.sim; }
std::string Server::result_json() const { return match_result_json(impl_->core.result); }

bool Server::write_result(const std::string& path, std::string& error) const {
  std::ofstream f(path);
  if (!f) { error = "cannot write result file '" + path + "'"; return false; }
  f << result_json();
  return static_cast<bool>(f);
}

}  // namespace fullback::sim::server
