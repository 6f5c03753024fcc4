// starter_view (view): look at the ball while it is known, scan otherwise. When a ball
// predictor is configured, a lost ball is looked for where the predictor expects it.
#include <array>
#include <string>

#include <fullback/sdk/plugin.h>

namespace {

using namespace fullback;

class StarterView final : public ViewBehaviour {
 public:
  static constexpr std::array kParams{
      ParamSpec{"lost_after", "int", "3", "cycles without seeing the ball before scanning"},
      ParamSpec{"near_ball_width", "string", "narrow", "view width when the ball is within near_dist"},
      ParamSpec{"near_dist", "double", "10", "distance (m) below which near_ball_width is used"},
      ParamSpec{"ball_predictor", "string", "", "name of a predictor giving the ball position (x, y)"},
  };

  StarterView(const PluginContext& ctx, const Params& p)
      : ctx_(ctx),
        lost_after_(p.get<int>("lost_after", {.min = 0, .max = 100, .fallback = 3})),
        near_width_(width(p, "near_ball_width", "narrow")),
        near_dist_(p.get<double>("near_dist", {.min = 0, .max = 120, .fallback = 10})),
        predictor_name_(p.get<std::string>("ball_predictor", {.fallback = std::string()})) {}

  ViewDecision decide(const WorldView& w, const CommandSet&, const KickDecision*) override {
    ViewDecision d;
    const BallInfo& ball = w.ball();
    if (ball.pos_count <= lost_after_) {
      d.width = w.self().pos.dist(ball.pos) < near_dist_ ? near_width_ : ViewWidth::Normal;
      d.turn_neck = true;
      d.face_dir = (ball.pos - w.self().pos).dir_deg();
      return d;
    }
    if (const Predictor* pred = predictor_name_.empty() ? nullptr : ctx_.predictor(predictor_name_);
        pred && pred->output_size() >= 2) {
      std::array<double, 8> out{};
      pred->predict(w, std::span<double>(out.data(), std::min<std::size_t>(out.size(), pred->output_size())));
      d.width = ViewWidth::Normal;
      d.turn_neck = true;
      d.face_dir = (Vec2{out[0], out[1]} - w.self().pos).dir_deg();
      return d;
    }
    // Scan: wide view, neck swinging to one side and the other every three cycles.
    d.width = ViewWidth::Wide;
    d.turn_neck = true;
    d.face_dir = w.self().body + ((w.time() / 3) % 2 == 0 ? 90.0 : -90.0);
    return d;
  }

 private:
  static ViewWidth width(const Params& p, const char* key, const char* fallback) {
    const std::string s = p.get<std::string>(key, {.fallback = std::string(fallback)});
    if (auto v = parse_view_width(s)) return *v;
    throw ParamError(p.find(key)->where.str() + ": key '" + key + "' for " + p.owner() +
                     " must be narrow, normal or wide (got '" + s + "')");
  }

  const PluginContext& ctx_;
  int lost_after_;
  ViewWidth near_width_;
  double near_dist_;
  std::string predictor_name_;
};

}  // namespace

FULLBACK_PLUGIN(view, "starter_view", StarterView)
