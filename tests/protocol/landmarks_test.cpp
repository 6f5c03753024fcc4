#include <gtest/gtest.h>

#include <set>
#include <string>

#include <fullback/protocol/decoder.h>
#include <fullback/protocol/landmarks.h>

namespace fullback::protocol {
namespace {

TEST(Landmarks, TableMatchesSpecPositions) {
  EXPECT_EQ(kLandmarks[0].pos, Vec2(0, 0));
  EXPECT_EQ(kLandmarks[kLandmarkGoalRight].pos, Vec2(52.5, 0));
  EXPECT_TRUE(kLandmarks[kLandmarkGoalRight].goal);
  EXPECT_EQ(kLandmarks[kLandmarkGoalLeft].pos, Vec2(-52.5, 0));
  EXPECT_EQ(kLandmarks[7].pos, Vec2(52.5, 7.01));
  EXPECT_EQ(kLandmarks[18].pos, Vec2(-36, -20.16));
  EXPECT_EQ(kLandmarks[24].pos, Vec2(50, -39));
  EXPECT_EQ(kLandmarks[29].pos, Vec2(-50, -39));
  EXPECT_EQ(kLandmarks[35].pos, Vec2(50, 39));
  EXPECT_EQ(kLandmarks[47].pos, Vec2(57.5, 30));
  EXPECT_EQ(kLandmarks[54].pos, Vec2(-57.5, 30));
  std::set<std::pair<double, double>> distinct;
  int goals = 0;
  for (const Landmark& l : kLandmarks) {
    distinct.insert({l.pos.x, l.pos.y});
    goals += l.goal;
  }
  EXPECT_EQ(distinct.size(), static_cast<std::size_t>(kLandmarkCount));
  EXPECT_EQ(goals, 2);
  EXPECT_FALSE(landmark_position(-1).valid);
  EXPECT_FALSE(landmark_position(kLandmarkCount).valid);
  EXPECT_EQ(landmark_position(41).pos, Vec2(57.5, 0));
}

TEST(Landmarks, DecoderIdsAgreeWithTableNames) {
  // Each table name, sent in a see message, decodes to its own index.
  Decoder d;
  for (int i = 0; i < kLandmarkCount; ++i) {
    const std::string msg = "(see 0 ((" + std::string(kLandmarks[i].name) + ") 1 0))";
    ASSERT_EQ(d.decode(msg), MessageType::See) << msg;
    EXPECT_EQ(d.see().landmarks[0].id, i) << msg;
    EXPECT_EQ(d.see().landmarks[0].goal, kLandmarks[i].goal) << msg;
  }
}

}  // namespace
}  // namespace fullback::protocol
