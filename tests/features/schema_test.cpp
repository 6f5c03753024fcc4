// The one schema: layout, masks, normalisation, a stable hash, schema.json.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include <fullback/sdk/features/schema.h>

namespace {

using namespace fullback::features;

TEST(Schema, LayoutMatchesTheCompileTimeIndices) {
  const Schema& s = dataset_schema();
  ASSERT_EQ(s.width(), kRowWidth);
  EXPECT_EQ(s.index("meta.match"), kMetaMatch);
  EXPECT_EQ(s.index("meta.cycle"), kMetaCycle);
  EXPECT_EQ(s.index("cycle"), kRowFeatureBegin + kCycle);
  EXPECT_EQ(s.index("ball_x"), kRowFeatureBegin + kBallX);
  EXPECT_EQ(s.index("dribble_free_11"), kRowFeatureBegin + kDribbleFree0 + 11);
  EXPECT_EQ(s.index("tm1.side"), kRowFeatureBegin + column(Team::Ours, 0, kSide));
  EXPECT_EQ(s.index("tm11.m_stamina"), kRowFeatureBegin + column(Team::Ours, 10, kMaskStamina));
  EXPECT_EQ(s.index("op7.gca"), kRowFeatureBegin + column(Team::Theirs, 6, kGCA));
  EXPECT_EQ(s.index("op7.free_pass_angle"), -1) << "teammates only";
  EXPECT_EQ(s.index("label.first_kick_speed"), kRowLabelBegin + kLabelFirstKickSpeed);
  EXPECT_EQ(s.index("no such column"), -1);
  std::set<std::string> names;
  for (const Column& c : s.columns()) EXPECT_TRUE(names.insert(c.name).second) << "duplicate " << c.name;
}

TEST(Schema, EveryValueThatCanBeMissingNamesAMaskColumn) {
  const Schema& s = dataset_schema();
  const auto& cols = s.columns();
  EXPECT_EQ(cols[static_cast<std::size_t>(s.index("op3.stamina"))].mask, s.index("op3.m_stamina"));
  EXPECT_EQ(cols[static_cast<std::size_t>(s.index("op3.type_decay"))].mask, s.index("op3.m_type"));
  EXPECT_EQ(cols[static_cast<std::size_t>(s.index("tm2.vel_count"))].mask, s.index("tm2.m_vel"));
  EXPECT_EQ(cols[static_cast<std::size_t>(s.index("tm2.x"))].mask, s.index("tm2.m_present"));
  EXPECT_EQ(cols[static_cast<std::size_t>(s.index("ball_vteta"))].mask, s.index("m_ball_vel"));
  for (const Column& c : cols) {
    if (c.mask < 0) continue;
    EXPECT_EQ(cols[static_cast<std::size_t>(c.mask)].kind, ColumnKind::Mask) << c.name;
    EXPECT_EQ(cols[static_cast<std::size_t>(c.mask)].slot, c.slot) << c.name;
  }
}

TEST(Schema, HashIsStableAndJsonCarriesIt) {
  const Schema a, b;
  EXPECT_EQ(a.hash(), b.hash());
  EXPECT_EQ(a.hash_hex().size(), 16u);
  const std::string j = a.to_json();
  EXPECT_NE(j.find("\"hash\": \"" + a.hash_hex() + "\""), std::string::npos);
  EXPECT_NE(j.find("\"sortings\": [\"x\", \"x_fk\", \"unum\", \"unum_fk\", \"afc\", \"afc_fk\", \"ak\", \"ak_fk\", \"akg\", \"akg_fk\"]"),
            std::string::npos);
  EXPECT_NE(j.find("\"description\": [\"none\", \"direct\", \"lead\", \"through\", \"cross\", \"dribble\", \"hold\", \"shoot\", \"clear\"]"),
            std::string::npos);
  EXPECT_EQ(j, b.to_json());
}

TEST(Schema, NormaliseAppliesShiftAndScaleAndZeroesMissing) {
  std::vector<float> f(kFeatureCount, 0.0f);
  f[kBallX] = 52.5f;
  f[kCycle] = 3000.0f;
  f[static_cast<std::size_t>(column(Team::Theirs, 0, kTypeSpeedMax))] = 1.15f;
  f[static_cast<std::size_t>(column(Team::Theirs, 0, kStamina))] = std::nanf("");
  normalise_features(f);
  EXPECT_FLOAT_EQ(f[kBallX], 1.0f);
  EXPECT_FLOAT_EQ(f[kCycle], 0.5f);
  EXPECT_NEAR(f[static_cast<std::size_t>(column(Team::Theirs, 0, kTypeSpeedMax))], 1.0f, 1e-5);
  EXPECT_EQ(f[static_cast<std::size_t>(column(Team::Theirs, 0, kStamina))], 0.0f);
}

}  // namespace
