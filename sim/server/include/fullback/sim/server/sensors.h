#pragma once
// Player sensor messages built from the simulator state (docs/protocol.md §6.1, §6.2, §6.4):
// see, sense_body and fullstate in the v18/v19 layout. Each writer appends one message
// (without the NUL) to a reused buffer.
#include <random>
#include <string_view>

#include <fullback/sdk/world_state.h>
#include <fullback/sim/match_state.h>
#include <fullback/sim/server/text_buffer.h>

namespace fullback::sim::server {

/// Per-player state that lives in the server, not in the physics core.
struct SensorExtras {
  int version = 19;
  bool gaussian_see = false;
  Side attention_side = Side::Neutral;   ///< attentionto target (Neutral = none)
  int attention_unum = 0;
  int attention_count = 0;
};

/// Team names as an observer sees them (fixed names replace the real ones if set).
struct TeamNames {
  std::string_view left;
  std::string_view right;
  std::string_view of(Side s) const { return s == Side::Right ? right : left; }
};

void write_sense_body(TextBuffer& out, const MatchState& st, const GameParams& gp, int self_index,
                      const SensorExtras& extras);
void write_fullstate(TextBuffer& out, const MatchState& st, const GameParams& gp, int self_index);
void write_see(TextBuffer& out, const MatchState& st, const GameParams& gp, int self_index,
               const SensorExtras& extras, const TeamNames& names, std::mt19937& rng);

/// Q(v, q) = rint(v / q) * q (round half to even, as the server's rint).
double quantize(double v, double q);
/// The server's classic noisy distance: Q(exp(Q(ln(d + EPS), qstep)), 0.1).
double quantize_dist(double d, double qstep);

}  // namespace fullback::sim::server
