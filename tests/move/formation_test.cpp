// Formation files and their triangulated interpolation.
#include <gtest/gtest.h>

#include <random>
#include <sstream>
#include <string>

#include <fullback/sdk/plugin_params.h>

#include "delaunay.h"
#include "formation.h"

namespace {

using namespace fullback;
using namespace fullback::formation;

// Player k's base home is (-50 + 5k, k); corner samples shift it by half the ball position,
// the centre sample (ball at 0,0) lifts everyone by 3 m in y: not a linear function overall.
Vec2 base(int k) { return {-50.0 + 5.0 * k, static_cast<double>(k)}; }

std::string sample(const std::string& key, Vec2 ball, Vec2 shift) {
  std::ostringstream os;
  os << key << " = [" << ball.x << ", " << ball.y;
  for (int k = 1; k <= 11; ++k) os << ", " << base(k).x + shift.x << ", " << base(k).y + shift.y;
  os << "]\n";
  return os.str();
}

std::string square_file() {
  std::string t = "# test formation\n";
  int n = 1;
  for (Vec2 b : {Vec2{-10, -10}, Vec2{10, -10}, Vec2{10, 10}, Vec2{-10, 10}})
    t += sample("play_on_" + std::to_string(n++), b, b * 0.5);
  t += sample("play_on_5", {0, 0}, {0, 3});
  t += sample("their_set_play_1", {0, 0}, {-5, 0});
  return t;
}

TEST(Formation, ExactAtEverySample) {
  const auto set = FormationSet::parse(square_file(), "square.toml");
  const Formation& f = set.of(Situation::PlayOn);
  ASSERT_EQ(f.samples().size(), 5u);
  EXPECT_EQ(f.triangulation().triangles().size(), 4u);
  for (const Sample& s : f.samples())
    for (int k = 1; k <= 11; ++k) {
      const Vec2 p = f.position(k, s.ball);
      EXPECT_NEAR(p.x, s.players[static_cast<std::size_t>(k - 1)].x, 1e-9);
      EXPECT_NEAR(p.y, s.players[static_cast<std::size_t>(k - 1)].y, 1e-9);
    }
}

TEST(Formation, BarycentricBetweenSamples) {
  const auto set = FormationSet::parse(square_file(), "square.toml");
  // (5, 0) = 0.5 (0,0) + 0.25 (10,-10) + 0.25 (10,10): shift 0.5*(0,3) + 0.25*(5,-5) + 0.25*(5,5).
  const Vec2 p = set.of(Situation::PlayOn).position(4, {5, 0});
  EXPECT_NEAR(p.x, base(4).x + 2.5, 1e-9);
  EXPECT_NEAR(p.y, base(4).y + 1.5, 1e-9);
  // On the edge between (0,0) and (10,10): halfway.
  const Vec2 q = set.of(Situation::PlayOn).position(2, {5, 5});
  EXPECT_NEAR(q.x, base(2).x + 2.5, 1e-9);
  EXPECT_NEAR(q.y, base(2).y + 0.5 * 3 + 0.5 * 5, 1e-9);
}

TEST(Formation, NearestSampleOutsideTheTriangulation) {
  const auto set = FormationSet::parse(square_file(), "square.toml");
  const Vec2 p = set.of(Situation::PlayOn).position(9, {30, 12});  // nearest: ball (10, 10)
  EXPECT_NEAR(p.x, base(9).x + 5, 1e-9);
  EXPECT_NEAR(p.y, base(9).y + 5, 1e-9);
}

TEST(Formation, SituationsFallBackToTheMoreGeneralOne) {
  const auto set = FormationSet::parse(square_file(), "square.toml");
  EXPECT_FALSE(set.has_own(Situation::TheirCornerKick));
  EXPECT_NEAR(set.of(Situation::TheirCornerKick).position(6, {40, 30}).x, base(6).x - 5, 1e-9);  // their_set_play
  EXPECT_NEAR(set.of(Situation::OurKickIn).position(6, {5, 0}).x, base(6).x + 2.5, 1e-9);         // play_on
}

TEST(Formation, PlayModesMapToSituations) {
  EXPECT_EQ(situation_of(PlayMode::KickIn_l, Side::Left), Situation::OurKickIn);
  EXPECT_EQ(situation_of(PlayMode::KickIn_l, Side::Right), Situation::TheirKickIn);
  EXPECT_EQ(situation_of(PlayMode::CornerKick_r, Side::Right), Situation::OurCornerKick);
  EXPECT_EQ(situation_of(PlayMode::GoalKick_r, Side::Left), Situation::TheirGoalKick);
  EXPECT_EQ(situation_of(PlayMode::GoalieCatchBall_l, Side::Left), Situation::OurGoalieFreeKick);
  EXPECT_EQ(situation_of(PlayMode::Goal_l, Side::Left), Situation::TheirKickOff);  // we scored
  EXPECT_EQ(situation_of(PlayMode::Offside_l, Side::Left), Situation::TheirFreeKick);
  EXPECT_EQ(situation_of(PlayMode::PlayOn, Side::Left), Situation::PlayOn);
}

std::string error_of(const std::string& text) {
  try {
    FormationSet::parse(text, "bad.toml");
  } catch (const ParamError& e) {
    return e.what();
  }
  return "";
}

TEST(Formation, ErrorsNameTheFileLineAndProblem) {
  const std::string ok = sample("play_on_1", {0, 0}, {0, 0});
  EXPECT_NE(error_of(ok + "play_on_2 = [1, 2, 3]\n").find("bad.toml:2:"), std::string::npos);
  EXPECT_NE(error_of(ok + "play_on_2 = [1, 2, 3]\n").find("needs 24 numbers"), std::string::npos);
  EXPECT_NE(error_of(ok + sample("play_onn_2", {1, 1}, {})).find("bad.toml:2:1: key 'play_onn_2'"), std::string::npos)
      << error_of(ok + sample("play_onn_2", {1, 1}, {}));
  EXPECT_NE(error_of(ok + sample("play_on_2", {0, 0}, {1, 1})).find("repeats ball position"), std::string::npos);
  EXPECT_NE(error_of(sample("our_kick_off_1", {0, 0}, {})).find("no play_on samples"), std::string::npos);
  EXPECT_NE(error_of(ok + "play_on_2 = [1, 2, 3\n").find("bad.toml:"), std::string::npos);  // TOML syntax
  EXPECT_NE(error_of(sample("play_on_1", {0, 0}, {600, 0})).find("bad.toml:1:"), std::string::npos);  // off the pitch
  try {
    FormationSet::load_file("/nonexistent/f.toml");
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/f.toml: formation file cannot be read"), std::string::npos);
  }
}

TEST(Delaunay, EmptyCircumcircles) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(-50, 50), uy(-30, 30);
  std::vector<Vec2> pts;
  for (int i = 0; i < 40; ++i) pts.push_back({ux(rng), uy(rng)});
  const Triangulation t(pts);
  ASSERT_FALSE(t.triangles().empty());
  for (const Triangle& tri : t.triangles()) {
    const Vec2 a = pts[static_cast<std::size_t>(tri.v[0])], b = pts[static_cast<std::size_t>(tri.v[1])],
               c = pts[static_cast<std::size_t>(tri.v[2])];
    EXPECT_GT((b - a).cross(c - a), 0.0);  // counter-clockwise, not degenerate
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (static_cast<int>(i) == tri.v[0] || static_cast<int>(i) == tri.v[1] || static_cast<int>(i) == tri.v[2]) continue;
      // In-circle determinant: > 0 means p inside the circumcircle of the ccw triangle.
      const Vec2 p = pts[i];
      const Vec2 A = a - p, B = b - p, C = c - p;
      const double det = A.length2() * B.cross(C) - B.length2() * A.cross(C) + C.length2() * A.cross(B);
      EXPECT_LE(det, 1e-6) << "point " << i << " inside a circumcircle";
    }
  }
  // Every sample point is found in some triangle (on a vertex).
  for (const Vec2& p : pts) EXPECT_GE(t.locate(p), 0);
}

TEST(ShippedFormation, Default433LoadsAndIsSane) {
  const auto set = FormationSet::load_file(FULLBACK_FORMATIONS_DIR "/default-433.toml");
  const Formation& f = set.of(Situation::PlayOn);
  EXPECT_GE(f.samples().size(), 10u);
  EXPECT_GE(f.triangulation().triangles().size(), 10u);
  for (int k = 1; k <= 11; ++k) {
    for (Vec2 ball : {Vec2{0, 0}, Vec2{-40, 20}, Vec2{37, -18}, Vec2{52, 34}}) {
      const Vec2 p = f.position(k, ball);
      EXPECT_LE(std::fabs(p.x), 52.5);
      EXPECT_LE(std::fabs(p.y), 34.0);
    }
    EXPECT_LT(set.of(Situation::OurKickOff).position(k, {}).x, 0.0);
    EXPECT_GT(set.of(Situation::TheirKickOff).position(k, {}).length(), 9.15) << "player " << k;
  }
  EXPECT_TRUE(set.has_own(Situation::OurSetPlay));
  EXPECT_TRUE(set.has_own(Situation::TheirSetPlay));
  EXPECT_TRUE(set.has_own(Situation::OurGoalKick));
  // Homes follow the ball: the team is further forward when the ball is in their half.
  EXPECT_GT(f.position(10, {30, 0}).x, f.position(10, {-30, 0}).x + 20);
  // Forwards ahead of the ball in midfield (pass targets), backs behind it.
  EXPECT_GT(f.position(10, {0, 0}).x, 5.0);
  EXPECT_LT(f.position(3, {0, 0}).x, -10.0);
}

int in_penalty_area(const Formation& f, Vec2 ball, bool theirs) {
  int n = 0;
  for (int k = 2; k <= 11; ++k) {
    const Vec2 p = f.position(k, ball);
    if ((theirs ? p.x > 36.0 : p.x < -36.0) && std::fabs(p.y) < 20.16) ++n;
  }
  return n;
}

TEST(ShippedFormation, SetPlaysHaveTheirOwnShapes) {
  const auto set = FormationSet::load_file(FULLBACK_FORMATIONS_DIR "/default-433.toml");
  for (const double y : {-34.0, 34.0}) {
    // Our corner: at least four outfield players in their box; theirs: at least six in ours.
    EXPECT_GE(in_penalty_area(set.of(Situation::OurCornerKick), {52.5, y}, true), 4) << y;
    EXPECT_GE(in_penalty_area(set.of(Situation::TheirCornerKick), {-52.5, y}, false), 6) << y;
    // Play on with the ball at the same corner gives fewer: the corner samples are what does it.
    EXPECT_LT(in_penalty_area(set.of(Situation::PlayOn), {52.5, y}, true),
              in_penalty_area(set.of(Situation::OurCornerKick), {52.5, y}, true));
  }
  // Their goal kick: nobody of ours inside their penalty area (the rules keep us out).
  for (int k = 1; k <= 11; ++k)
    EXPECT_LE(set.of(Situation::TheirGoalKick).position(k, {47, 9}).x, 36.0 - 1.0) << "player " << k;
  EXPECT_TRUE(set.has_own(Situation::TheirGoalieFreeKick));
}

}  // namespace
