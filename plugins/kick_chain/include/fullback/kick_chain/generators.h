#pragma once
// Action generators. Each is a stateless function of (scene, config, predicted state, depth):
// it proposes the actions the holder of that state could make, with their success estimates,
// into a fixed-capacity buffer. `depth` is the chain position of the proposed action (1 = the
// action executed now, on the real ball); each generator runs only up to its configured depth.
#include <array>

#include <fullback/kick_chain/chain_config.h>
#include <fullback/kick_chain/chain_types.h>

namespace fullback::kick_chain {

class ActionBuffer {
 public:
  static constexpr int kCapacity = 320;
  void clear() { n_ = 0; }
  bool push(const ChainAction& a) {
    if (n_ >= kCapacity) return false;
    a_[static_cast<std::size_t>(n_++)] = a;
    return true;
  }
  int size() const { return n_; }
  const ChainAction& operator[](int i) const { return a_[static_cast<std::size_t>(i)]; }

 private:
  std::array<ChainAction, kCapacity> a_{};
  int n_ = 0;
};

/// Direct, lead and through passes to every usable, onside teammate.
void generate_passes(const Scene& sc, const ChainConfig& cfg, const PredictState& s, int depth, ActionBuffer& out);
/// Crosses from the wings to teammates in front of goal.
void generate_crosses(const Scene& sc, const ChainConfig& cfg, const PredictState& s, int depth, ActionBuffer& out);
/// Dribbles in the configured directions and lengths.
void generate_dribbles(const Scene& sc, const ChainConfig& cfg, const PredictState& s, int depth, ActionBuffer& out);
/// Keeping the ball for hold_steps cycles.
void generate_hold(const Scene& sc, const ChainConfig& cfg, const PredictState& s, int depth, ActionBuffer& out);
/// The best shot across the goal mouth (a final action).
void generate_shoot(const Scene& sc, const ChainConfig& cfg, const PredictState& s, int depth, ActionBuffer& out);

/// The best shot from the holder of s (success 0 when none); used by the generator and the evaluator.
ChainAction best_shot(const Scene& sc, const ChainConfig& cfg, const PredictState& s, bool root);

/// The one-kick shot (from the root) whose first opponent arrives latest relative to the ball,
/// even when it arrives first: what a pressed holder in range shoots when nothing else is
/// possible. `margin` gets that step margin; success 0 when out of range.
ChainAction last_resort_shot(const Scene& sc, const ChainConfig& cfg, const PredictState& s, int& margin);

/// The one-kick direct pass (from the root) to the usable, onside teammate his nearest opponent
/// reaches latest relative to him, even when first; `margin` gets that step margin (-kNever:
/// nobody to pass to). What a pressed holder plays instead of a blind clearing kick.
ChainAction last_resort_pass(const Scene& sc, const ChainConfig& cfg, const PredictState& s, int& margin);

/// All generators, each gated by its max depth.
void generate_all(const Scene& sc, const ChainConfig& cfg, const PredictState& s, int depth, ActionBuffer& out);

}  // namespace fullback::kick_chain
