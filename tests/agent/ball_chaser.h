#pragma once
// A decision maker for the player-loop tests: every cycle one body command (before kick-off a
// move to a spot given by the uniform number, then turn to the ball, dash to it, kick it towards
// the goal when it is close) and a neck turn towards the ball. The loop under test must not care
// what decides; the teams that really play are plugin configurations (plugin_host's tests).
#include <fullback/agent/decision_maker.h>
#include <fullback/sdk/geom/angle.h>

namespace fullback::test {

class BallChaser final : public agent::DecisionMaker {
 public:
  void decide(const agent::DecisionInput& in, CommandSet& out) override {
    const WorldState& wm = in.wm;
    if (wm.play_mode == PlayMode::BeforeKickOff) {
      out.body = Move{-5.0 - 3.0 * wm.self.unum, 0.0};
      return;
    }
    if (!wm.ball.pos_valid()) {
      out.body = Turn{60.0};
      return;
    }
    const Vec2 to_ball = wm.ball.pos - wm.self.pos;
    const double rel = normalize_deg(to_ball.dir_deg() - wm.self.body);
    if (wm.self.kickable) {
      const double to_goal = normalize_deg((Vec2{52.5, 0.0} - wm.self.pos).dir_deg() - wm.self.body);
      out.body = Kick{100.0, to_goal};
    } else if (angle_diff_deg(rel, 0.0) > 15.0) {
      out.body = Turn{rel};
    } else {
      out.body = Dash{100.0, 0.0};
    }
    const double neck = normalize_deg(to_ball.dir_deg() - wm.self.face);
    if (angle_diff_deg(neck, 0.0) > 5.0) out.turn_neck = TurnNeck{neck};
  }
};

}  // namespace fullback::test
