#include "run_loop.h"

#include <algorithm>

#include <fullback/sim/server/coach_view.h>
#include <fullback/sim/server/sensors.h>

#include "server_core.h"

namespace fullback::sim::server {
namespace {

constexpr int kSynchTimeoutMs = 1250;
constexpr int kMaxMissedInRow = 20;
// Before the first kick-off every synch cycle lasts at least this long, as in rcssserver.
constexpr int kBeforeKickOffCycleMs = 50;

int ms_until(std::chrono::steady_clock::time_point tp) {
  const auto d = std::chrono::duration_cast<std::chrono::milliseconds>(tp - std::chrono::steady_clock::now()).count();
  return d < 0 ? 0 : static_cast<int>(d) + 1;
}

}  // namespace

void RunLoop::poll(int timeout_ms) { core_.transport.poll(timeout_ms, handler_); }

void RunLoop::run() {
  if (core_.server_params().synch_mode) run_synch();
  else run_normal();
  core_.transport.flush();
}

bool RunLoop::anyone_waiting() const {
  const auto& clients = core_.transport.clients();
  return std::any_of(clients.begin(), clients.end(), [](const auto& c) { return c->alive && c->waiting_done; });
}

void RunLoop::run_synch() {
  int missed_in_row = 0;
  while (!core_.finished && !core_.stop.load()) {
    step_and_send();
    if (core_.finished) break;
    if (wait_for_done()) {
      missed_in_row = 0;
      continue;
    }
    ++core_.result.missed_cycles;
    core_.console("Someone missed a cycle at " + std::to_string(core_.state().time));
    for (const auto& c : core_.transport.clients()) c->waiting_done = false;
    if (++missed_in_row >= kMaxMissedInRow) core_.finish("too_many_timeouts");
  }
}

bool RunLoop::wait_for_done() {
  const auto cycle_start = Clock::now();
  for (const auto& c : core_.transport.clients()) {
    if (!c->alive) continue;
    const bool waited = c->kind == ClientKind::Player ? core_.state().players[c->index].enabled : c->eye;
    if (!waited) continue;
    c->waiting_done = true;
    core_.send_text(*c, "(think)");
  }
  const auto deadline = cycle_start + std::chrono::milliseconds(kSynchTimeoutMs);
  const bool before_first_kick_off = core_.state().time == 0 && core_.state().play_mode == PlayMode::BeforeKickOff;
  const auto min_end = cycle_start + std::chrono::milliseconds(before_first_kick_off ? kBeforeKickOffCycleMs : 0);
  while (!core_.stop.load()) {
    const bool waiting = anyone_waiting();
    const auto now = Clock::now();
    if (!waiting && now >= min_end) break;
    if (waiting && now >= deadline) break;
    poll(ms_until(waiting ? deadline : min_end));
    if (!anyone_waiting() && Clock::now() >= min_end) { poll(0); break; }
  }
  return !anyone_waiting();
}

void RunLoop::run_normal() {
  const ServerParams& sp = core_.server_params();
  const auto step = std::chrono::milliseconds(std::max(1, sp.simulator_step * std::max(1, sp.slow_down_factor)));
  auto next = Clock::now() + step;
  while (!core_.finished && !core_.stop.load()) {
    poll(std::min(ms_until(next), 10));
    if (Clock::now() >= next) {
      step_and_send();
      next += step;
    }
  }
}

void RunLoop::step_and_send() {
  core_.sim.step();
  if (core_.state().play_mode != last_mode_) {
    if (core_.state().play_mode == PlayMode::PlayOn) core_.play_on_since = core_.state().time;
    last_mode_ = core_.state().play_mode;
  }
  core_.hearing.refill(core_.server_params());
  core_.flush_referee();
  auto_mode_tick();
  core_.broadcast_type_changes();
  ++core_.result.steps;
  for (int i = 0; i < kPlayerSlots; ++i) {
    const Client* c = core_.slot_client[i];
    log_extras_[i] = c ? LogPlayerExtras{c->extras.attention_side, c->extras.attention_unum, c->extras.attention_count}
                       : LogPlayerExtras{};
  }
  core_.game_log.write_step(core_.state(), core_.params(), core_.team_name[0], core_.team_name[1], log_extras_.data());
  send_sensors();
  if (core_.cfg.max_cycles >= 0 && core_.result.steps >= core_.cfg.max_cycles) core_.finish("max_cycles");
}

// In rcssserver's order: sense_body (and fullstate), hear, the due see messages, the coaches'
// global view.
void RunLoop::send_sensors() {
  const ServerParams& sp = core_.server_params();
  TextBuffer& out = core_.out;
  auto active_player = [&](const Client& c) {
    return c.alive && c.kind == ClientKind::Player && core_.state().players[c.index].enabled;
  };
  for (const auto& c : core_.transport.clients()) {
    if (!active_player(*c)) continue;
    out.clear();
    write_sense_body(out, core_.state(), core_.params(), c->index, c->extras);
    core_.send(*c, out);
    if ((c->side == Side::Left && sp.fullstate_l) || (c->side == Side::Right && sp.fullstate_r)) {
      out.clear();
      write_fullstate(out, core_.state(), core_.params(), c->index);
      core_.send(*c, out);
    }
  }
  core_.hearing.deliver(core_);
  for (const auto& c : core_.transport.clients()) {
    if (!active_player(*c)) continue;
    ++c->see_counter;
    if (c->see_counter < see_period_cycles(core_.state().players[c->index].view_width)) continue;
    c->see_counter = 0;
    out.clear();
    write_see(out, core_.state(), core_.params(), c->index, c->extras, core_.names_for(c->side), core_.sim.rng().engine());
    core_.send(*c, out);
  }
  for (const auto& c : core_.transport.clients()) {
    if (!c->alive || c->kind == ClientKind::Player || !c->eye) continue;
    out.clear();
    write_global_view(out, "see_global", core_.state(), core_.params(),
                      c->kind == ClientKind::Coach ? core_.names_for(c->side) : core_.real_names(), false);
    core_.send(*c, out);
  }
}

void RunLoop::auto_mode_tick() {
  const ServerParams& sp = core_.server_params();
  if (!sp.auto_mode) return;
  if (core_.state().play_mode == PlayMode::BeforeKickOff) {
    ++wait_steps_;
    const bool full = core_.connected_players() >= 2 * kTeamSize;
    const bool due = core_.kicked_off ? wait_steps_ >= sp.kick_off_wait
                                      : (full && wait_steps_ >= sp.kick_off_wait) || wait_steps_ >= sp.connect_wait;
    if (due) {
      core_.do_kick_off();
      wait_steps_ = 0;
    }
  } else {
    wait_steps_ = 0;
  }
  if (core_.state().play_mode == PlayMode::TimeOver && ++over_steps_ >= sp.game_over_wait) core_.finish("game_over");
}

}  // namespace fullback::sim::server
