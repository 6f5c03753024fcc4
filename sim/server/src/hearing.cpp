#include "hearing.h"

#include <algorithm>
#include <cmath>

#include "server_core.h"

namespace fullback::sim::server {
namespace {
constexpr std::size_t kMaxPendingSays = 256;
}  // namespace

Hearing::Hearing() { says_.reserve(64); }

void Hearing::reset_capacity(int slot, int hear_max) { capacity_[slot][0] = capacity_[slot][1] = hear_max; }

void Hearing::refill(const ServerParams& sp) {
  for (auto& cap : capacity_)
    for (int& v : cap) v = std::min(sp.hear_max, v + sp.hear_inc);
}

void Hearing::add_say(int speaker_slot, std::string_view text) {
  if (says_.size() < kMaxPendingSays) says_.push_back({speaker_slot, FixedText<128>(text)});
}

void Hearing::add_trainer_say(std::string_view text) { trainer_says_.emplace_back(text); }

void Hearing::add_coach_message(int team, int deliver_at, int clang_version, std::string_view text) {
  coach_messages_.push_back({team, deliver_at, clang_version, std::string(text)});
}

void Hearing::deliver(ServerCore& core) {
  for (const auto& c : core.transport.clients()) {
    if (!c->alive) continue;
    if (c->kind == ClientKind::Player) deliver_to_player(core, *c);
    else deliver_to_observer(core, *c);
  }
  says_.clear();
  trainer_says_.clear();
  const int steps = core.result.steps;
  std::erase_if(coach_messages_, [steps](const CoachMessage& m) { return m.deliver_at <= steps; });
}

void Hearing::deliver_to_player(ServerCore& core, Client& c) {
  TextBuffer& out = core.out;
  const int t = core.state().time;
  for (const auto& ts : trainer_says_) {
    out.clear();
    out.put("(hear ").put_int(t).put(" coach \"").put(ts).put("\")");
    core.send(c, out);
  }
  for (const auto& cm : coach_messages_) {
    if (cm.team != ServerCore::team_of(c.side) || cm.deliver_at > core.result.steps) continue;
    out.clear();
    out.put("(hear ").put_int(t).put(cm.team == 0 ? " online_coach_left " : " online_coach_right ");
    // A player that did not declare a clang range covering the message gets a placeholder.
    if (c.clang_min <= cm.version && cm.version <= c.clang_max) out.put(cm.text);
    else out.put("(unsupported_clang)");
    out.put(')');
    core.send(c, out);
  }
  deliver_player_says(core, c);
}

// Own messages always come back; the others within audio_cut_dist, attentionto first, the rest
// shuffled, each from the listener's capacity for the speaker's team.
void Hearing::deliver_player_says(ServerCore& core, Client& c) {
  TextBuffer& out = core.out;
  const ServerParams& sp = core.server_params();
  const int t = core.state().time;
  const Player& me = core.state().players[c.index];
  order_.clear();
  for (std::size_t k = 0; k < says_.size(); ++k) {
    if (says_[k].speaker == c.index) {
      out.clear();
      out.put("(hear ").put_int(t).put(" self \"").put(says_[k].text.view()).put("\")");
      core.send(c, out);
    } else if (core.state().players[says_[k].speaker].pos.dist(me.pos) <= sp.audio_cut_dist) {
      order_.push_back(static_cast<int>(k));
    }
  }
  if (order_.empty()) return;
  std::shuffle(order_.begin(), order_.end(), core.sim.rng().engine());
  if (c.extras.attention_side != Side::Neutral) {
    const int target = player_index(c.extras.attention_side, c.extras.attention_unum);
    std::stable_partition(order_.begin(), order_.end(), [&](int k) { return says_[k].speaker == target; });
  }
  for (int k : order_) {
    const Player& speaker = core.state().players[says_[k].speaker];
    const int team = speaker.side == c.side ? 0 : 1;
    int& cap = capacity_[c.index][team];
    out.clear();
    if (cap >= sp.hear_decay) {
      cap -= sp.hear_decay;
      if (!c.ear_complete[team]) continue;
      const Vec2 rel = speaker.pos - me.pos;
      double dir = std::atan2(rel.y, rel.x) - me.body * (M_PI / 180.0);
      while (dir > M_PI) dir -= 2 * M_PI;
      while (dir < -M_PI) dir += 2 * M_PI;
      out.put("(hear ").put_int(t).put(' ').put_int(static_cast<long>(dir * 180.0 / M_PI));
      if (team == 0) out.put(" our ").put_int(speaker.unum);
      else out.put(" opp");
      out.put(" \"").put(says_[k].text.view()).put("\")");
    } else {
      if (!c.ear_partial[team]) continue;
      out.put("(hear ").put_int(t);
      if (team == 0) out.put(" our ").put_int(speaker.unum).put(')');
      else out.put(" opp)");
    }
    core.send(c, out);
  }
}

// Online coaches always listen, the trainer after (ear on): every say, with no distance limit.
void Hearing::deliver_to_observer(ServerCore& core, Client& c) {
  const bool listens = c.kind == ClientKind::Coach || c.ear;
  if (!listens) return;
  TextBuffer& out = core.out;
  const int t = core.state().time;
  if (c.kind == ClientKind::Coach) {
    for (const auto& ts : trainer_says_) {  // the trainer's say reaches coaches as a referee message
      out.clear();
      out.put("(hear ").put_int(t).put(" referee ").put(ts).put(')');
      core.send(c, out);
    }
  }
  for (const auto& s : says_) {
    const Player& speaker = core.state().players[s.speaker];
    out.clear();
    out.put("(hear ").put_int(t).put(" (p \"").put(core.team_name_of(speaker.side)).put("\" ");
    out.put_int(speaker.unum);
    if (speaker.goalie) out.put(" goalie");
    out.put(") \"").put(s.text.view()).put("\")");
    core.send(c, out);
  }
}

}  // namespace fullback::sim::server
