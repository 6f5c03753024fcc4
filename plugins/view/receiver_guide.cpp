#include "receiver_guide.h"

#include <algorithm>

namespace fullback::view {

ReceiverGuide::ReceiverGuide(const PluginContext& ctx, const Params& p)
    : ctx_(&ctx),
      stale_count_(p.get<int>("guide_stale_count", {.min = 0, .max = 100, .fallback = 2})),
      min_probability_(p.get<double>("guide_min_probability", {.min = 0, .max = 1, .fallback = 0})),
      near_ball_(p.get<double>("guide_near_ball", {.min = 0, .max = 30, .fallback = 0})) {
  const std::string name = p.get<std::string>("guide_predictor", {.fallback = std::string()});
  // pass_unum (the receiver given a pass) rather than target_unum, whose answer is the holder
  // himself for every hold and dribble.
  const std::string output = p.get<std::string>("guide_output", {.fallback = std::string("pass_unum")});
  if (name.empty()) return;
  const auto* where = p.find("guide_predictor");
  const std::string at = (where ? where->where.str() : p.table_pos().str()) + ": guide_predictor for " + p.owner() + ": ";
  try {
    predictor_ = &ctx.require_predictor(name);
    receiver_ = &predictor_->require_output(output, OutputKind::Probabilities);
  } catch (const ParamError& e) {
    throw ParamError(at + e.what());
  }
  out_.assign(predictor_->output_size(), 0.0);
}

const PlayerInfo* ReceiverGuide::stale_receiver(const WorldView& w, const KickDecision* kick, int lost_count) const {
  if (!predictor_) return nullptr;
  if (kick && (kick->category == KickDecision::Category::Shoot || kick->category == KickDecision::Category::Clear))
    return nullptr;
  if (!w.is_play_on() && !w.kickable()) return nullptr;
  const bool near = w.kickable() || (near_ball_ > 0 && w.ball().pos_valid() && w.self().pos.dist(w.ball().pos) <= near_ball_);
  if (!near) return nullptr;
  predictor_->predict(world_for(*ctx_, *predictor_, w), out_);
  const std::size_t best = receiver_->argmax(out_);
  const auto probs = receiver_->of(out_);
  if (best >= probs.size() || probs[best] < min_probability_) return nullptr;
  const int unum = receiver_->argmax_label_int(out_, static_cast<int>(best) + 1);
  if (unum == w.self().unum) return nullptr;
  const PlayerInfo* mate = w.teammate(unum);
  if (!mate || mate->pos_count <= stale_count_ || mate->pos_count >= lost_count) return nullptr;
  return mate;
}

}  // namespace fullback::view
