#pragma once
// The predictor-guided part of the tactical view (Cyrus 2021 TDP): the ball holder asks a
// predictor whom it would pass to; when its information about that teammate is stale, the view
// looks at him this cycle instead of scanning, so the pass is planned on a fresh position.
#include <string>
#include <vector>

#include <fullback/sdk/plugin.h>

namespace fullback::view {

class ReceiverGuide {
 public:
  /// Reads the guide_* parameters. With guide_predictor set, the predictor must be configured for
  /// this player and have the `guide_output` distribution (default `pass_unum`): otherwise a
  /// ParamError at load time.
  ReceiverGuide(const PluginContext& ctx, const Params& p);

  bool enabled() const { return predictor_ != nullptr; }

  /// The teammate to look at this cycle: when self holds the ball (or is within guide_near_ball of
  /// it), the predicted receiver (probability >= guide_min_probability, not self) is known but
  /// seen more than guide_stale_count cycles ago (and fewer than lost_count). nullptr otherwise,
  /// and when this cycle's kick decision is a shot or a clearance (no receiver to see).
  const PlayerInfo* stale_receiver(const WorldView& w, const KickDecision* kick, int lost_count) const;

 private:
  const PluginContext* ctx_ = nullptr;
  const Predictor* predictor_ = nullptr;
  const PredictorOutput* receiver_ = nullptr;
  int stale_count_ = 2;
  double min_probability_ = 0;
  double near_ball_ = 0;
  mutable std::vector<double> out_;  // the predictor's output, sized once at load
};

}  // namespace fullback::view
