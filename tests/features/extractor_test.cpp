// The extractor on constructed scenes, against values computed by hand (docs/dataset.md gives
// each definition).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <fullback/sdk/features/extractor.h>
#include <fullback/sdk/features/schema.h>
#include <fullback/testkit/scenario.h>

namespace {

using namespace fullback;
using namespace fullback::features;
using testkit::Scenario;

constexpr double kDeg = 180.0 / M_PI;

// Holder #5 at (10, 0) with the ball at (10.5, 0); teammate #9 at (30, 0); their goalie #1 at
// (50, 0) and #2 at (20, 5); one player of unknown team; offside line at x = 20.
Scenario scene() {
  Scenario s = Scenario{}.time(123).self(5, {10, 0}, 0.0).ball({10.5, 0}, {1.0, 1.0}).teammate(9, {30, 0}, {0.3, -0.4});
  s.opponent(1, {50, 0}, true).opponent(2, {20, 5}).unknown_player({-20, 10});
  s.raw_state().offside_line_x = 20;
  s.raw_state().offside_line_count = 3;
  return s;
}

struct Extracted {
  std::vector<float> f = std::vector<float>(kFeatureCount);
  ExtractInfo info;
  float at(Team t, int slot, PlayerFeature p) const { return f[static_cast<std::size_t>(column(t, slot, p))]; }
  float g(int i) const { return f[static_cast<std::size_t>(i)]; }
};

Extracted extract(const Scenario& s) {
  Extracted e;
  e.info = extract_features(s.view(), e.f);
  return e;
}

TEST(Extractor, BallAndOtherFeatures) {
  const auto e = extract(scene());
  EXPECT_FLOAT_EQ(e.g(kBallX), 10.5f);
  EXPECT_FLOAT_EQ(e.g(kBallY), 0.0f);
  EXPECT_FLOAT_EQ(e.g(kBallRX), 0.5f);
  EXPECT_FLOAT_EQ(e.g(kBallR), 0.5f);
  EXPECT_FLOAT_EQ(e.g(kBallTeta), 0.0f);
  EXPECT_FLOAT_EQ(e.g(kBallVR), static_cast<float>(std::sqrt(2.0)));
  EXPECT_FLOAT_EQ(e.g(kBallVTeta), 45.0f);
  EXPECT_EQ(e.g(kMaskBallPos), 1.0f);
  EXPECT_EQ(e.g(kMaskBallVel), 1.0f);
  EXPECT_EQ(e.g(kCycle), 123.0f);
  EXPECT_EQ(e.g(kOffsideCount), 3.0f);
  // Sector 0 ([0, 30) deg from the holder) holds #2 (26.6 deg, sqrt(125) m) and the goalie
  // (0 deg, 40 m): the nearer counts. Every other sector is free: the 30 m cap.
  EXPECT_FLOAT_EQ(e.g(kDribbleFree0), static_cast<float>(std::sqrt(125.0)));
  for (int k = 1; k < kDribbleSectors; ++k) EXPECT_FLOAT_EQ(e.g(kDribbleFree0 + k), 30.0f) << k;
  EXPECT_EQ(e.info.unplaced, 1) << "the player of unknown team has no slot";
}

TEST(Extractor, SlotsAreCanonicalByShirtNumber) {
  const auto e = extract(scene());
  for (int slot = 0; slot < kSlotsPerTeam; ++slot) {
    EXPECT_EQ(e.at(Team::Ours, slot, kMaskPresent), (slot == 4 || slot == 8) ? 1.0f : 0.0f) << slot;
    EXPECT_EQ(e.at(Team::Theirs, slot, kMaskPresent), slot <= 1 ? 1.0f : 0.0f) << slot;
  }
  EXPECT_EQ(e.at(Team::Ours, 4, kUnum), 5.0f);
  EXPECT_EQ(e.at(Team::Ours, 4, kIsKicker), 1.0f);
  EXPECT_EQ(e.at(Team::Ours, 8, kIsKicker), 0.0f);
  EXPECT_EQ(e.at(Team::Theirs, 1, kUnum), 2.0f);
  // An empty slot: every value NaN, every mask 0.
  for (int i = 0; i < kTeammateSlotWidth; ++i) {
    const float v = e.f[static_cast<std::size_t>(slot_begin(Team::Ours, 0) + i)];
    if (i >= kMaskPresent) EXPECT_EQ(v, 0.0f) << i;
    else EXPECT_TRUE(std::isnan(v)) << i;
  }
}

TEST(Extractor, TeammateGeometry) {
  const auto e = extract(scene());
  const int s = 8;  // #9 at (30, 0); ball at (10.5, 0)
  EXPECT_FLOAT_EQ(e.at(Team::Ours, s, kRX), 20.0f);
  EXPECT_FLOAT_EQ(e.at(Team::Ours, s, kR), 20.0f);
  EXPECT_FLOAT_EQ(e.at(Team::Ours, s, kTeta), 0.0f);
  EXPECT_FLOAT_EQ(e.at(Team::Ours, s, kVR), 0.5f);
  EXPECT_FLOAT_EQ(e.at(Team::Ours, s, kVTeta), static_cast<float>(std::atan2(-0.4, 0.3) * kDeg));
  EXPECT_FLOAT_EQ(e.at(Team::Ours, s, kDirectPassDist), 19.5f);
  // Only #2 (10.7 m from the ball) is no farther than the receiver (19.5 m): atan(5 / 9.5).
  EXPECT_FLOAT_EQ(e.at(Team::Ours, s, kFreePassAngle), static_cast<float>(std::atan2(5.0, 9.5) * kDeg));
  EXPECT_FLOAT_EQ(e.at(Team::Ours, s, kNearestOppDist), static_cast<float>(std::sqrt(125.0)));
  // Posts at (52.5, +-7.01): +-atan(7.01 / 22.5); the goalie at (50, 0) splits it in two halves.
  EXPECT_FLOAT_EQ(e.at(Team::Ours, s, kFreeShootAngle), static_cast<float>(std::atan2(7.01, 22.5) * kDeg));
  EXPECT_FLOAT_EQ(e.at(Team::Ours, s, kGCA), 0.0f);
  EXPECT_FLOAT_EQ(e.at(Team::Ours, s, kGCD), 22.5f);
  EXPECT_EQ(e.at(Team::Ours, s, kOffside), 1.0f) << "x 30 > offside line 20 and > ball";
  EXPECT_EQ(e.at(Team::Ours, 4, kOffside), 0.0f) << "the holder is behind the ball";
  // The holder relative to itself.
  EXPECT_FLOAT_EQ(e.at(Team::Ours, 4, kR), 0.0f);
  EXPECT_FLOAT_EQ(e.at(Team::Ours, 4, kTeta), 0.0f);
}

TEST(Extractor, FreeShootAngleWithoutBlockersIsTheWholeMouth) {
  Scenario s = Scenario{}.self(9, {42.5, 0}, 0.0).ball({43, 0});
  auto e = extract(s);
  EXPECT_FLOAT_EQ(e.at(Team::Ours, 8, kFreeShootAngle), static_cast<float>(2 * std::atan2(7.01, 10.0) * kDeg));
  // A defender outside the triangle (behind the holder) blocks nothing; one on the goal line
  // at the post's y blocks nothing either (the gap to it is the whole mouth).
  s.opponent(3, {30, 0}).opponent(4, {52.5, 7.01});
  e = extract(s);
  EXPECT_FLOAT_EQ(e.at(Team::Ours, 8, kFreeShootAngle), static_cast<float>(2 * std::atan2(7.01, 10.0) * kDeg));
  // At or behind the goal line there is no mouth to see.
  e = extract(Scenario{}.self(9, {52.5, 3}, 0.0).ball({52.6, 3}));
  EXPECT_EQ(e.at(Team::Ours, 8, kFreeShootAngle), 0.0f);
}

TEST(Extractor, OpponentFeaturesAndUnknownsAreMaskedNotInvented) {
  Scenario s = scene();
  WorldState& ws = s.raw_state();
  for (int i = 0; i < ws.player_count; ++i) {
    PlayerInfo& p = ws.players[static_cast<std::size_t>(i)];
    if (p.unum == 2 && p.side != ws.self.side) { p.type_id = -1; p.vel_count = kNeverSeen; p.body_count = kNeverSeen; }
  }
  const auto e = extract(s);
  // #2 at (20, 5): their goal is ours, (-52.5, 0).
  EXPECT_FLOAT_EQ(e.at(Team::Theirs, 1, kGCA), static_cast<float>(std::atan2(-5.0, -72.5) * kDeg));
  EXPECT_FLOAT_EQ(e.at(Team::Theirs, 1, kGCD), static_cast<float>(std::hypot(72.5, 5.0)));
  EXPECT_FLOAT_EQ(e.at(Team::Theirs, 1, kRX), 10.0f);
  EXPECT_FLOAT_EQ(e.at(Team::Theirs, 1, kTeta), static_cast<float>(std::atan2(5.0, 10.0) * kDeg));
  EXPECT_EQ(column(Team::Theirs, 1, kFreePassAngle), -1) << "teammate-only features have no opponent column";
  EXPECT_EQ(e.at(Team::Theirs, 1, kMaskType), 0.0f);
  EXPECT_TRUE(std::isnan(e.at(Team::Theirs, 1, kTypeSpeedMax)));
  EXPECT_EQ(e.at(Team::Theirs, 1, kMaskVel), 0.0f);
  EXPECT_TRUE(std::isnan(e.at(Team::Theirs, 1, kVX)));
  EXPECT_TRUE(std::isnan(e.at(Team::Theirs, 1, kVelCount)));
  EXPECT_EQ(e.at(Team::Theirs, 1, kMaskBody), 0.0f);
  EXPECT_TRUE(std::isnan(e.at(Team::Theirs, 1, kBody)));
  EXPECT_EQ(e.at(Team::Theirs, 1, kMaskStamina), 0.0f) << "opponents' stamina is never seen";
  EXPECT_TRUE(std::isnan(e.at(Team::Theirs, 1, kStamina)));
  // Known types are real numbers: type 0's speed max and kickable distance.
  EXPECT_EQ(e.at(Team::Theirs, 0, kMaskType), 1.0f);
  EXPECT_FLOAT_EQ(e.at(Team::Theirs, 0, kTypeSpeedMax), 1.05f);
  EXPECT_FLOAT_EQ(e.at(Team::Theirs, 0, kTypeKickableDist), 0.3f + 0.7f + 0.085f);
  // The holder knows its own stamina.
  EXPECT_EQ(e.at(Team::Ours, 4, kMaskStamina), 1.0f);
  EXPECT_FLOAT_EQ(e.at(Team::Ours, 4, kStamina), 8000.0f);
}

TEST(Extractor, UnnumberedPlayersFillFreeSlotsWithTheNumberMissing) {
  Scenario s = scene();
  s.opponent(0, {0, -10});  // seen without number
  const auto e = extract(s);
  EXPECT_EQ(e.at(Team::Theirs, 2, kMaskPresent), 1.0f) << "first free opponent slot";
  EXPECT_EQ(e.at(Team::Theirs, 2, kMaskUnum), 0.0f);
  EXPECT_TRUE(std::isnan(e.at(Team::Theirs, 2, kUnum)));
  EXPECT_FLOAT_EQ(e.at(Team::Theirs, 2, kY), -10.0f);
}

TEST(Extractor, UnknownBallIsMissingAndDerivedFeaturesUseTheHolder) {
  Scenario s = scene();
  s.ball_info().pos_count = kNeverSeen;
  const auto e = extract(s);
  EXPECT_EQ(e.g(kMaskBallPos), 0.0f);
  EXPECT_EQ(e.g(kMaskBallVel), 0.0f);
  for (int i = kBallX; i <= kBallVTeta; ++i) EXPECT_TRUE(std::isnan(e.g(i))) << i;
  EXPECT_FLOAT_EQ(e.at(Team::Ours, 8, kDirectPassDist), 20.0f) << "from the holder at (10, 0)";
}

TEST(Extractor, NaNExactlyWhereAMaskSaysMissing) {
  Scenario s = scene();
  s.opponent(0, {0, -10});
  const auto e = extract(s);
  const auto& cols = dataset_schema().columns();
  for (int i = 0; i < kFeatureCount; ++i) {
    const Column& c = cols[static_cast<std::size_t>(kRowFeatureBegin + i)];
    const float v = e.f[static_cast<std::size_t>(i)];
    if (c.kind == ColumnKind::Mask) {
      EXPECT_TRUE(v == 0.0f || v == 1.0f) << c.name;
      continue;
    }
    bool known = true;
    if (c.mask >= 0) known = e.f[static_cast<std::size_t>(c.mask - kRowFeatureBegin)] > 0.5f;
    if (c.team >= 0) {
      const Team t = c.team == 0 ? Team::Ours : Team::Theirs;
      known = known && e.at(t, c.slot, kMaskPresent) > 0.5f;
    }
    EXPECT_EQ(std::isnan(v), !known) << c.name;
  }
}

TEST(Extractor, LabelsOfEachCategory) {
  std::vector<float> l(kLabelCount);
  KickDecision d;
  d.category = KickCategory::Pass;
  d.description = KickDescription::ThroughPass;
  d.target_unum = 9;
  d.target = {30, -4};
  d.first_kick_dir = -7.5;
  d.first_kick_speed = 2.4;
  extract_labels(d, 5, l);
  EXPECT_EQ(l[kLabelCategory], static_cast<float>(KickCategory::Pass));
  EXPECT_EQ(l[kLabelDescription], static_cast<float>(KickDescription::ThroughPass));
  EXPECT_EQ(l[kLabelTargetUnum], 9.0f);
  EXPECT_EQ(l[kLabelTargetX], 30.0f);
  EXPECT_EQ(l[kLabelTargetY], -4.0f);
  EXPECT_EQ(l[kLabelFirstKickAngle], -7.5f);
  EXPECT_FLOAT_EQ(l[kLabelFirstKickSpeed], 2.4f);
  d.category = KickCategory::Dribble;
  d.target_unum = 0;
  extract_labels(d, 5, l);
  EXPECT_EQ(l[kLabelTargetUnum], 5.0f) << "a dribble's target is the holder";
  d.category = KickCategory::Clear;
  extract_labels(d, 5, l);
  EXPECT_EQ(l[kLabelTargetUnum], 0.0f) << "a clearance has no target player";
}

}  // namespace
