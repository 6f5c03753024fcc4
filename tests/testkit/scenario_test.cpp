#include <gtest/gtest.h>

#include <fullback/sdk/plugin_params.h>
#include <fullback/testkit/scenario.h>

namespace {

using namespace fullback;
using testkit::Scenario;

TEST(Scenario, DerivesKickableAndDistances) {
  const auto near = Scenario{}.self(1, {0, 0}).ball({1.0, 0});
  EXPECT_TRUE(near.state().self.kickable);
  EXPECT_DOUBLE_EQ(near.state().self.ball_dist, 1.0);
  const auto far = Scenario{}.self(1, {0, 0}).ball({1.2, 0}).teammate(2, {3, 4});
  EXPECT_FALSE(far.state().self.kickable);
  EXPECT_DOUBLE_EQ(far.state().players[0].dist_from_self, 5.0);
}

TEST(Scenario, FromToml) {
  const auto s = Scenario::from_toml(R"(
time = 42
play_mode = "free_kick_r"
side = "right"
source = "fullstate"
[self]
unum = 4
pos = [1, 2]
body = 90
view_width = "wide"
[ball]
pos = [1.5, 2]
pos_count = 1
[[teammates]]
unum = 5
pos = [10, 0]
[[opponents]]
unum = 1
goalie = true
pos = [50, 0]
)");
  const WorldState& st = s.state();
  EXPECT_EQ(st.time, 42);
  EXPECT_EQ(st.source, WorldSource::Fullstate);
  EXPECT_EQ(st.self.unum, 4);
  EXPECT_EQ(st.self.view_width, ViewWidth::Wide);
  EXPECT_TRUE(st.self.kickable);
  EXPECT_TRUE(s.view().is_our_set_play());
  ASSERT_NE(s.view().their_goalie(), nullptr);
  EXPECT_EQ(s.view().teammate(5)->pos, Vec2(10, 0));
}

TEST(Scenario, TomlErrorsNameThePosition) {
  try {
    Scenario::from_toml("[self]\nunum = 4\npoz = [1, 2]\n", "s.toml");
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_STREQ(e.what(), "s.toml:3:7: unknown key 'poz' in self");
  }
  try {
    Scenario::from_toml("play_mode = \"playon\"\n", "s.toml");
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_STREQ(e.what(), "s.toml:1:13: unknown play_mode 'playon'");
  }
}

}  // namespace
