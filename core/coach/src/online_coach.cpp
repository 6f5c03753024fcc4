#include <fullback/coach/online_coach.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fullback::coach {

using protocol::MessageType;

OnlineCoach::OnlineCoach(CoachSettings settings) : s_(std::move(settings)) {
  plan_.fill(-1);
  last_seen_.fill(-1);
  s_.choice.order = full_order(s_.choice.order);
}

void OnlineCoach::on_message(MessageType type, const protocol::Decoder& d) {
  switch (type) {
    case MessageType::Init:
      if (d.init().ok_form && d.init().side != Side::Neutral) side_ = d.init().side;
      break;
    case MessageType::ServerParam:
      server_ = d.server_params();
      ledger_.set_params(server_, player_, ledger_.type_count());
      break;
    case MessageType::PlayerParam:
      player_ = d.player_params();
      ledger_.set_params(server_, player_, std::min(player_.player_types, kMaxPlayerTypes));
      break;
    case MessageType::PlayerTypeMsg: {
      const PlayerType& t = d.player_type();
      if (t.id < 0 || t.id >= kMaxPlayerTypes) break;
      types_[static_cast<std::size_t>(t.id)] = t;
      type_seen_[static_cast<std::size_t>(t.id)] = true;
      const int count = std::clamp(player_.player_types, 1, kMaxPlayerTypes);
      if (!types_known_ && std::all_of(type_seen_.begin(), type_seen_.begin() + count, [](bool b) { return b; }))
        on_types_complete();
      break;
    }
    case MessageType::SeeGlobal:
      on_see_global(d.see_global());
      break;
    case MessageType::Hear: {
      const auto& h = d.hear();
      if (h.sender != protocol::HearMessage::Sender::Referee || !h.has_play_mode) break;
      mode_ = h.play_mode;
      if (h.time >= 0) time_ = std::max(time_, h.time);
      ledger_.on_time(time_);
      if (mode_ == PlayMode::TimeOver) game_over_ = true;
      break;
    }
    case MessageType::ChangePlayerType: {
      const auto& c = d.change_player_type();
      if (c.has_type && !c.goalie_form) apply_type(c.unum, c.type_id);
      break;
    }
    case MessageType::Ok:
      if (d.reply().what == "change_player_type") on_answer(true, d.reply().what, d.reply().rest);
      break;
    case MessageType::Warning:
    case MessageType::Error:
      if (refusal_from_reply(d.reply().what) != Refusal::None ||
          (d.reply().what == "illegal_command_form" && !pending_.empty()))
        on_answer(false, d.reply().what, d.reply().rest);
      break;
    default:
      break;
  }
}

void OnlineCoach::on_types_complete() {
  types_known_ = true;
  const int count = std::clamp(player_.player_types, 1, kMaxPlayerTypes);
  ledger_.set_params(server_, player_, count);
  profiles_.clear();
  for (int i = 0; i < count; ++i) {
    PlayerType t = types_[static_cast<std::size_t>(i)];
    t.id = i;
    profiles_.push_back(profile_type(t, server_));
  }
  plan_ = plan_types(profiles_, ledger_.first_budget(), s_.choice);
}

void OnlineCoach::on_see_global(const protocol::SeeGlobalMessage& m) {
  if (m.time < 0) return;
  time_ = m.time;
  ledger_.on_time(time_);
  std::array<bool, 12> here{};
  for (int i = 0; i < m.player_count; ++i) {
    const auto& p = m.players[static_cast<std::size_t>(i)];
    if (p.team != s_.team_name || p.unum < 1 || p.unum > 11) continue;
    const auto u = static_cast<std::size_t>(p.unum);
    here[u] = true;
    // Metres run: only steps between consecutive cycles, and no teleports (moves, kick-off placing).
    if (last_seen_[u] == m.time - 1) {
      const double step = std::hypot(p.x - last_x_[u], p.y - last_y_[u]);
      if (std::isfinite(step) && step < 3.0) run_[u] += step;
    }
    if (last_seen_[u] != m.time) {
      last_x_[u] = p.x;
      last_y_[u] = p.y;
      last_seen_[u] = m.time;
    }
  }
  for (int u = 1; u <= 11; ++u) ledger_.set_present(u, here[static_cast<std::size_t>(u)]);
  seen_global_ = true;
}

void OnlineCoach::apply_type(int unum, int type) {
  if (unum < 1 || unum > 11 || (ledger_.substituted(unum) && ledger_.type_of(unum) == type)) return;
  ledger_.on_type_changed(unum, type, time_);
  run_[static_cast<std::size_t>(unum)] = 0;  // a fresh player
}

bool OnlineCoach::pending_for(int unum) const {
  return std::any_of(pending_.begin(), pending_.end(), [&](const TypeRequest& r) { return r.unum == unum; });
}

bool OnlineCoach::tired_stoppage() const {
  if (time_ <= 0 || !ledger_.kicked_off()) return false;
  switch (mode_) {
    case PlayMode::Goal_l: case PlayMode::Goal_r:
    case PlayMode::BeforeKickOff:   // half time
    case PlayMode::KickOff_l: case PlayMode::KickOff_r:
      return true;
    default:
      return false;
  }
}

std::vector<TypeRequest> OnlineCoach::decide() {
  std::vector<TypeRequest> out;
  if (!ready() || game_over_) return out;
  if (!ledger_.kicked_off() && time_ == 0) {
    // Before any see_global nobody is known to be here: ask for everyone, the server says
    // no_such_player for the absent and they are asked again once they show up.
    for (const int u : s_.choice.order) {
      const auto i = static_cast<std::size_t>(u);
      const int t = plan_[i];
      if (t < 0 || gave_up_[i] || pending_for(u)) continue;
      if (ledger_.substituted(u) && ledger_.type_of(u) == t) continue;
      if (seen_global_ ? !ledger_.present(u) : absent_[i]) continue;
      SubstitutionLedger probe = ledger_;
      if (!seen_global_) probe.set_present(u, true);
      if (probe.check(u, t, mode_, time_) != Refusal::None) continue;
      out.push_back({u, t, false});
    }
  } else if (s_.substitute_tired && tired_stoppage() && time_ >= s_.substitute_from_cycle && tired_tried_at_ != time_ &&
             pending_.empty()) {
    tired_tried_at_ = time_;
    std::vector<int> tired;
    for (int u = 1; u <= 11; ++u) {
      const auto i = static_cast<std::size_t>(u);
      if (!s_.goalie[i] && ledger_.present(u) && run_[i] >= s_.tired_distance) tired.push_back(u);
    }
    std::stable_sort(tired.begin(), tired.end(), [&](int a, int b) {
      return run_[static_cast<std::size_t>(a)] > run_[static_cast<std::size_t>(b)];
    });
    SubstitutionLedger probe = ledger_;
    for (const int u : tired) {
      if (probe.subs_left() <= 0) break;
      const int t = choose_type(s_.choice.want[static_cast<std::size_t>(u)], profiles_, probe.budget_for(u, mode_, time_), s_.choice);
      if (t < 0) continue;
      out.push_back({u, t, true});
      probe.on_type_changed(u, t, time_);  // what the server will count once it accepts
    }
  }
  for (const auto& r : out) pending_.push_back(r);
  return out;
}

std::string OnlineCoach::command(const TypeRequest& r) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "(change_player_type %d %d)", r.unum, r.type);
  return buf;
}

std::string OnlineCoach::describe(const TypeRequest& r) const {
  const auto i = static_cast<std::size_t>(r.unum);
  char buf[256];
  const char* role = s_.role[i].empty() ? "?" : s_.role[i].c_str();
  if (r.type >= 0 && r.type < static_cast<int>(profiles_.size())) {
    const TypeProfile& p = profiles_[static_cast<std::size_t>(r.type)];
    std::snprintf(buf, sizeof buf,
                  "player %d (%s, wants %s) -> type %d: top speed %.3f m/cycle after %d dashes, %.1f stamina/m, kickable %.3f m%s",
                  r.unum, role, want_name(s_.choice.want[i]), r.type, p.real_speed_max, p.cycles_to_top_speed,
                  p.stamina_per_metre, p.kickable_area, r.tired ? ", tired after " : "");
  } else {
    std::snprintf(buf, sizeof buf, "player %d (%s) -> type %d", r.unum, role, r.type);
  }
  std::string s = buf;
  if (r.tired) {
    std::snprintf(buf, sizeof buf, "%.0f m", run_[i]);
    s += buf;
  }
  return s;
}

void OnlineCoach::on_answer(bool ok, std::string_view what, std::string_view rest) {
  if (pending_.empty()) return;  // an answer to nothing we asked: ignore
  const TypeRequest r = pending_.front();
  pending_.pop_front();
  char head[96];
  std::snprintf(head, sizeof head, "fullback-coach %s: cycle %d %s ", s_.team_name.c_str(), time_,
                r.tired ? "substitution" : "assignment");
  const auto i = static_cast<std::size_t>(r.unum);
  if (ok) {
    ++accepted_;
    lines_.push_back(head + describe(r) + " accepted (ok change_player_type " + std::string(rest) + ")");
    apply_type(r.unum, r.type);  // rcssserver announces the change before its ok, fullback-sim after it
    return;
  }
  ++refused_;
  const Refusal why = refusal_from_reply(what);
  if (why == Refusal::NoSuchPlayer) {  // asked again when see_global shows it
    ledger_.set_present(r.unum, false);
    absent_[i] = true;
  }
  else if (!r.tired) gave_up_[i] = true;
  lines_.push_back(head + describe(r) + " refused (" + std::string(what) + ")");
}

std::vector<std::string> OnlineCoach::take_lines() {
  std::vector<std::string> out;
  out.swap(lines_);
  return out;
}

}  // namespace fullback::coach
