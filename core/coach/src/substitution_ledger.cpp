#include <fullback/coach/substitution_ledger.h>

#include <algorithm>

namespace fullback::coach {

namespace {
constexpr std::array<std::string_view, 8> kNames = {
    "", "cannot_sub_while_playon", "cannot_sub_while_penalty_shootouts", "no_subs_left", "out_of_range_player_type",
    "no_left_of_that_type", "no_such_player", "max_of_that_type_on_field"};
}

std::string_view refusal_name(Refusal r) { return kNames[static_cast<std::size_t>(r)]; }

Refusal refusal_from_reply(std::string_view what) {
  for (std::size_t i = 1; i < kNames.size(); ++i)
    if (what == kNames[i]) return static_cast<Refusal>(i);
  return Refusal::None;
}

void SubstitutionLedger::set_params(const ServerParams& server, const PlayerParams& player, int type_count) {
  type_count_ = std::clamp(type_count, 1, kMaxPlayerTypes);
  pt_max_ = player.pt_max;
  subs_max_ = player.subs_max;
  allow_mult_default_ = player.allow_mult_default_type;
  // half_time is sent in seconds of 100 ms cycles (docs/protocol.md §4); negative = no time limit.
  if (server.half_time < 0 || server.simulator_step <= 0) {
    last_cycle_ = -1;
  } else {
    const long per_sec = 1000 / server.simulator_step;
    last_cycle_ = static_cast<int>(std::min<long>(
        (static_cast<long>(server.half_time) * server.nr_normal_halfs + static_cast<long>(server.extra_half_time) * server.nr_extra_halfs) *
            per_sec,
        1 << 30));
  }
}

void SubstitutionLedger::set_present(int unum, bool present) {
  if (valid(unum)) present_[static_cast<std::size_t>(unum)] = present;
}

void SubstitutionLedger::on_time(int time) {
  if (kicked_off_ || time <= 0) return;
  kicked_off_ = true;
  used_.fill(0);
  for (int u = 1; u <= 11; ++u) {
    const int t = type_[static_cast<std::size_t>(u)];
    if (present_[static_cast<std::size_t>(u)] && t >= 0 && t < kMaxPlayerTypes) ++used_[static_cast<std::size_t>(t)];
  }
}

void SubstitutionLedger::on_type_changed(int unum, int type, int time) {
  if (!valid(unum) || type < 0 || type >= kMaxPlayerTypes) return;
  const auto u = static_cast<std::size_t>(unum);
  on_time(time);
  if (kicked_off_ && time > 0) {
    ++subs_used_;
    ++used_[static_cast<std::size_t>(type)];
  }
  type_[u] = type;
  substituted_[u] = true;
  present_[u] = true;  // the server only changes players it has
}

int SubstitutionLedger::on_field(int type) const {
  int n = 0;
  for (int u = 1; u <= 11; ++u) {
    const auto i = static_cast<std::size_t>(u);
    // Before kick-off, players nobody changed hold no type yet.
    if (present_[i] && (substituted_[i] || kicked_off_) && type_[i] == type) ++n;
  }
  return n;
}

Refusal SubstitutionLedger::check(int unum, int type, PlayMode mode, int time) const {
  if (mode == PlayMode::PlayOn) return Refusal::PlayOn;
  if (last_cycle_ >= 0 && time >= last_cycle_) return Refusal::TimeUp;
  if (kicked_off_ && time > 0 && subs_used_ >= subs_max_) return Refusal::NoSubsLeft;
  if (type < 0 || type >= type_count_) return Refusal::OutOfRange;
  if (kicked_off_ && !unlimited(type) && used_[static_cast<std::size_t>(type)] >= pt_max_) return Refusal::NoneLeftOfType;
  if (!present(unum)) return Refusal::NoSuchPlayer;
  if (!unlimited(type) && on_field(type) >= pt_max_ && !(substituted(unum) && type_of(unum) == type)) return Refusal::MaxOnField;
  return Refusal::None;
}

TypeBudget SubstitutionLedger::budget_for(int unum, PlayMode mode, int time) const {
  TypeBudget b;
  b.type_count = type_count_;
  for (int t = 0; t < type_count_; ++t)
    b.left[static_cast<std::size_t>(t)] = check(unum, t, mode, time) == Refusal::None ? 1 : 0;
  return b;
}

TypeBudget SubstitutionLedger::first_budget() const {
  TypeBudget b;
  b.type_count = type_count_;
  for (int t = 0; t < type_count_; ++t) b.left[static_cast<std::size_t>(t)] = unlimited(t) ? 11 : std::max(pt_max_, 0);
  return b;
}

}  // namespace fullback::coach
