// Skills allocate nothing per call: this binary counts global operator new calls
// (fullback_test_counting_new) and runs every skill around a scene with opponents.
#include <memory>

#include <fullback/sdk/skills/skills.h>
#include <fullback/test/counting_new.h>

#include <gtest/gtest.h>

#include "scene.h"

namespace fullback::skills {
namespace {

TEST(SkillsAllocations, NoneOnAnyCall) {
  auto scene = std::make_unique<test::Scene>();  // allocated before counting starts
  test::Scene& s = *scene;
  s.self({0, 0}, 20.0, {0.2, 0.1}).ball({0.6, 0.2}, {0.3, -0.2});
  s.opponent({2.0, 1.0}, 180.0);
  s.opponent({-6.0, 3.0}, 0.0, {0.3, 0.0});
  s.teammate({8.0, -4.0}, 90.0);
  s.ws.self.goalie = true;
  auto table = std::make_unique<InterceptTable>();
  const long before = fullback::test::new_calls();
  for (int i = 0; i < 3; ++i) {
    CommandSet cmd;
    turn_to_point(s.ws, Vec2{10, 10}, cmd);
    go_to_point(s.ws, Vec2{-10, 5}, cmd);
    smart_kick(s.ws, Vec2{-30, 0}, 2.5, cmd);
    hold_ball(s.ws, cmd);
    dribble(s.ws, Vec2{30, 0}, cmd);
    tackle(s.ws, Vec2{30, 0}, TackleOptions{}, cmd);
    goalie_catch(s.ws, cmd);
    intercept(s.ws, cmd);
    table->update(s.ws);
    s.ball({6.0, -3.0}, {-1.0, 0.8});  // the not-kickable paths on the next rounds
    dribble(s.ws, Vec2{30, 0}, cmd);
    intercept(s.ws, cmd);
    table->update(s.ws);
    s.ball({0.6, 0.2}, {0.3, -0.2});
  }
  EXPECT_EQ(fullback::test::new_calls() - before, 0);
  EXPECT_GE(table->self_steps(), 0);
}

}  // namespace
}  // namespace fullback::skills
