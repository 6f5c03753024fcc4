#include <fullback/param_wire/param_table.h>

#include <gtest/gtest.h>

#include <algorithm>

namespace fullback::param_wire {
namespace {

TEST(ParamTable, ServerTableIsSortedAndHasTheV19Entries) {
  const auto& t = server_param_table();
  EXPECT_TRUE(std::is_sorted(t.begin(), t.end(), [](auto& a, auto& b) { return a.name < b.name; }));
  EXPECT_EQ(t.size(), 200u);
  EXPECT_EQ(std::count_if(t.begin(), t.end(), [](auto& e) { return e.since <= 18; }), 196);
}

TEST(ParamTable, PlayerTablesHoldEveryEntryOfTheirMessages) {
  const auto& p = player_param_table();
  EXPECT_EQ(p.size(), 29u);
  EXPECT_TRUE(std::is_sorted(p.begin(), p.end(), [](auto& a, auto& b) { return a.name < b.name; }));
  const auto& t = player_type_table();
  ASSERT_EQ(t.size(), 30u);
  EXPECT_EQ(t.front().name, "id");
  EXPECT_EQ(t.back().name, "land_focus_dist_noise_rate");
  EXPECT_EQ(std::count_if(t.begin(), t.end(), [](auto& e) { return e.since <= 18; }), 26);
}

TEST(ParamTable, SetsEveryKindFromWireText) {
  ServerParams p;
  EXPECT_EQ(set_param(p, "ball_decay", "0.93"), ParamSetResult::Ok);
  EXPECT_DOUBLE_EQ(p.ball_decay, 0.93);
  EXPECT_EQ(set_param(p, "half_time", "15"), ParamSetResult::Ok);
  EXPECT_EQ(p.half_time, 15);
  EXPECT_EQ(set_param(p, "synch_mode", "1"), ParamSetResult::Ok);
  EXPECT_TRUE(p.synch_mode);
  EXPECT_EQ(set_param(p, "game_log_dir", "\"/tmp/x\""), ParamSetResult::Ok);
  EXPECT_EQ(p.game_log_dir, "/tmp/x");
  EXPECT_EQ(set_param(p, "stopped_ball_vel", "5.8783e-18"), ParamSetResult::Ok);
  EXPECT_NEAR(p.stopped_ball_vel, 5.8783e-18, 1e-25);
}

TEST(ParamTable, RejectsUnknownNamesAndBadValues) {
  ServerParams p;
  EXPECT_EQ(set_param(p, "no_such_param", "1"), ParamSetResult::UnknownName);
  EXPECT_EQ(set_param(p, "half_time", "1.5"), ParamSetResult::BadValue);
  // Whole numbers beyond an int (the fuzzer's 2.2e107) are refused, not converted.
  const int half_time = p.half_time;
  EXPECT_EQ(set_param(p, "half_time", "2.22222e+107"), ParamSetResult::BadValue);
  EXPECT_EQ(set_param(p, "half_time", "3000000000"), ParamSetResult::BadValue);
  EXPECT_EQ(set_param(p, "half_time", "inf"), ParamSetResult::BadValue);
  EXPECT_EQ(p.half_time, half_time);
  PlayerType t;
  EXPECT_EQ(set_param(t, "id", "1e20"), ParamSetResult::BadValue);
  EXPECT_EQ(set_param(p, "ball_decay", "fast"), ParamSetResult::BadValue);
  EXPECT_EQ(set_param(p, "synch_mode", "2"), ParamSetResult::BadValue);
  EXPECT_DOUBLE_EQ(p.ball_decay, 0.94);
}

TEST(ParamTable, PlayerTypeFieldsByWireName) {
  PlayerType t;
  EXPECT_EQ(set_param(t, "id", "3"), ParamSetResult::Ok);
  EXPECT_EQ(set_param(t, "kickable_margin", "0.75"), ParamSetResult::Ok);
  EXPECT_EQ(t.id, 3);
  EXPECT_NEAR(t.kickable_area(), 0.3 + 0.085 + 0.75, 1e-12);
  EXPECT_EQ(set_param(t, "bogus", "1"), ParamSetResult::UnknownName);
}

TEST(ParamFormat, PrintsLikeIostreamDefaults) {
  EXPECT_EQ(format_param_value(125.0959), "125.096");
  EXPECT_EQ(format_param_value(3.0), "3");
  EXPECT_EQ(format_param_value(0.00125), "0.00125");
  EXPECT_EQ(format_param_value(5.8783e-18), "5.8783e-18");
}

}  // namespace
}  // namespace fullback::param_wire
