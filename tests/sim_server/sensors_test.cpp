#include <gtest/gtest.h>

#include <set>

#include <fullback/sim/server/coach_view.h>
#include <fullback/sim/server/sensors.h>

#include "fixture_util.h"

namespace fullback::sim::server {
namespace {

Player make_player(Side side, int unum, Vec2 pos, double body = 0, double neck = 0) {
  Player p;
  p.side = side;
  p.unum = unum;
  p.enabled = true;
  p.pos = pos;
  p.body = body;
  p.neck = neck;
  return p;
}

GameParams default_params() {
  GameParams gp;
  gp.type_count = 18;
  for (int i = 0; i < 18; ++i) gp.types[i].id = i;
  return gp;
}

/// A busy match state: 22 players spread over the pitch, some kicking, tackling, a goalie.
MatchState busy_state() {
  MatchState st;
  st.time = 123;
  st.play_mode = PlayMode::PlayOn;
  st.ball.pos = {3.2, -1.7};
  st.ball.vel = {0.8, 0.3};
  for (int u = 1; u <= 11; ++u) {
    Player& l = st.player(Side::Left, u);
    l = make_player(Side::Left, u, {-50.0 + 9.0 * u, -30.0 + 5.5 * u}, 17.0 * u - 90, (u % 3) * 20.0 - 20);
    l.vel = {0.1 * (u % 4), -0.05 * (u % 3)};
    Player& r = st.player(Side::Right, u);
    r = make_player(Side::Right, u, {48.0 - 8.5 * u, 28.0 - 5.0 * u}, 180 - 23.0 * u, 0);
    r.vel = {-0.2, 0.01 * u};
  }
  st.player(Side::Left, 1).goalie = true;
  st.player(Side::Right, 1).goalie = true;
  st.player(Side::Left, 4).kick_cycles = 1;
  st.player(Side::Right, 6).tackle_cycles = 5;
  st.player(Side::Left, 6).pos = {st.player(Side::Left, 5).pos.x + 1.5, st.player(Side::Left, 5).pos.y};  // close form
  return st;
}

std::set<std::string> item_shapes(const std::vector<std::string>& lines) {
  std::set<std::string> out;
  for (const auto& l : lines)
    for (const auto& it : testing::top_level_items(l)) out.insert(testing::shape(it));
  return out;
}

TEST(SenseBody, AtConnectionEqualsRecording) {
  const auto recorded = testing::received("v19_init_player.txt", "(sense_body ");
  ASSERT_FALSE(recorded.empty());
  MatchState st;
  st.players[0] = make_player(Side::Left, 1, {-3, -37});
  TextBuffer out;
  write_sense_body(out, st, default_params(), 0, SensorExtras{});
  EXPECT_EQ(std::string(out.view()), recorded[0]);
}

TEST(SenseBody, TruncatesAnglesThroughRadians) {
  MatchState st;
  st.players[0] = make_player(Side::Left, 1, {0, 0}, 30, 30);
  TextBuffer out;
  write_sense_body(out, st, default_params(), 0, SensorExtras{});
  // Standing player: speed direction is trunc(norm(0 - body - neck)); a 30 degree neck reads 29.
  EXPECT_NE(out.view().find("(speed 0 -59)"), std::string_view::npos) << out.view();
  EXPECT_NE(out.view().find("(head_angle 29)"), std::string_view::npos) << out.view();
  st.players[0].vel = {0.3, 0.4};
  st.players[0].neck = 0;
  out.clear();
  write_sense_body(out, st, default_params(), 0, SensorExtras{});
  EXPECT_NE(out.view().find("(speed 0.5 23)"), std::string_view::npos) << out.view();
}

TEST(SenseBody, EveryRecordedFormIsOneOfOurs) {
  const auto recorded = testing::received("match_sense_body.txt", "(sense_body ");
  ASSERT_GT(recorded.size(), 50u);
  std::set<std::string> ours;
  const GameParams gp = default_params();
  for (int variant = 0; variant < 48; ++variant) {
    MatchState st;
    Player p = make_player(Side::Left, 10, {1, 2}, 10, 5);
    p.view_width = static_cast<ViewWidth>(variant / 16);
    p.collided_ball = variant & 1;
    p.collided_player = variant & 2;
    p.collided_post = variant & 4;
    p.tackle_cycles = 3;
    st.players[9] = p;
    SensorExtras ex;
    if (variant & 8) { ex.attention_side = Side::Left; ex.attention_unum = 3; }
    TextBuffer out;
    write_sense_body(out, st, gp, 9, ex);
    ours.insert(testing::shape(out.view()));
  }
  std::size_t matched = 0;
  for (const auto& r : recorded) {
    EXPECT_TRUE(ours.count(testing::shape(r))) << r;
    matched += ours.count(testing::shape(r));
  }
  EXPECT_EQ(matched, recorded.size());
}

TEST(See, AtParkingSpotEqualsRecordingUpToVelocityHiding) {
  const auto recorded = testing::received("v19_init_player.txt", "(see ");
  ASSERT_FALSE(recorded.empty());
  MatchState st;
  st.players[0] = make_player(Side::Left, 1, {-3, -37});
  std::mt19937 rng(1);
  TextBuffer out;
  write_see(out, st, default_params(), 0, SensorExtras{}, TeamNames{"ProtoL", ""}, rng);
  const auto ours = testing::top_level_items(out.view());
  const auto theirs = testing::top_level_items(recorded[0]);
  ASSERT_EQ(ours.size(), theirs.size()) << out.view() << "\n" << recorded[0];
  // Name, distance and direction text identical; distchg/dirchg are hidden at random past 20 m.
  auto name_dist_dir = [](const std::string& s) {
    std::size_t p = s.find(')') + 1;
    for (int k = 0; k < 2 && p != std::string::npos; ++k) p = s.find_first_of(" )", p + 1);
    return s.substr(0, p);
  };
  for (std::size_t i = 0; i < ours.size(); ++i) {
    EXPECT_EQ(name_dist_dir(ours[i]), name_dist_dir(theirs[i])) << ours[i] << " vs " << theirs[i];
    EXPECT_TRUE(testing::shape(ours[i]) == testing::shape(theirs[i]) || ours[i].find(" 0 0)") == std::string::npos ||
                theirs[i].find(" 0 0)") == std::string::npos)
        << ours[i] << " vs " << theirs[i];
  }
}

TEST(See, EveryObjectFormIsARecordedOne) {
  std::set<std::string> recorded = item_shapes(testing::received("match_see.txt", "(see "));
  for (auto& s : item_shapes(testing::received("v19_init_player.txt", "(see "))) recorded.insert(s);
  // Forms documented from real traffic in docs/protocol.md 6.1.11 but not in the trimmed sample.
  recorded.insert("((p S) N N t)");
  recorded.insert("((p S) N N N t)");
  ASSERT_GT(recorded.size(), 20u);
  const MatchState st = busy_state();
  const GameParams gp = default_params();
  std::mt19937 rng(7);
  std::size_t objects = 0;
  std::set<std::string> kinds;
  for (ViewWidth w : {ViewWidth::Narrow, ViewWidth::Normal, ViewWidth::Wide}) {
    for (int i = 0; i < kPlayerSlots; ++i) {
      MatchState s = st;
      s.players[i].view_width = w;
      TextBuffer out;
      write_see(out, s, gp, i, SensorExtras{}, TeamNames{"HeliosL", "HeliosR"}, rng);
      EXPECT_EQ(out.view().substr(0, 9), "(see 123 ");
      for (const auto& it : testing::top_level_items(out.view())) {
        const auto sh = testing::shape(it);
        EXPECT_TRUE(recorded.count(sh)) << sh << " in " << out.view();
        kinds.insert(sh.substr(0, 4));
        ++objects;
      }
    }
  }
  EXPECT_GT(objects, 1000u);
  // Flags, goals, ball, players and lines all occurred, plus the close forms.
  for (const char* k : {"((f ", "((g ", "((b)", "((p ", "((l ", "((P)"}) EXPECT_TRUE(kinds.count(k)) << k;
}

TEST(See, ViewConeAndFocusPoint) {
  MatchState st;
  st.players[0] = make_player(Side::Left, 1, {0, 0}, 0, 0);
  st.ball.pos = {10, 0};
  st.players[11] = make_player(Side::Right, 1, {-20, 0});  // behind: not seen
  const GameParams gp = default_params();
  std::mt19937 rng(3);
  TextBuffer out;
  write_see(out, st, gp, 0, SensorExtras{}, TeamNames{"A", "B"}, rng);
  EXPECT_NE(out.view().find("((b) 10 0 0 0)"), std::string_view::npos) << out.view();
  EXPECT_EQ(out.view().find("((p"), std::string_view::npos) << out.view();
  EXPECT_EQ(out.view().find("(g l)"), std::string_view::npos);
  EXPECT_NE(out.view().find("((g r) 52.5 0)"), std::string_view::npos) << out.view();
  EXPECT_NE(out.view().find("((l r) 52.5 90)"), std::string_view::npos) << out.view();
  // A focus point on the ball removes the ball's quantisation error (half of it, averaged).
  st.ball.pos = {13.7, 0};
  out.clear();
  write_see(out, st, gp, 0, SensorExtras{}, TeamNames{"A", "B"}, rng);
  const bool classic = out.view().find("((b) " + std::string("13.5")) != std::string_view::npos ||
                       out.view().find("((b) 13.9") != std::string_view::npos;
  EXPECT_TRUE(classic || out.view().find("((b) 13.7") != std::string_view::npos);
  const std::string before(out.view());
  st.players[0].focus_dist = 13.7;
  out.clear();
  write_see(out, st, gp, 0, SensorExtras{}, TeamNames{"A", "B"}, rng);
  const double d_classic = quantize_dist(13.7, 0.1);
  const double q_f = std::exp(quantize(std::log(13.7 + 1e-10), 0.1));
  const double expected = quantize(13.7 - (0.0 + (13.7 - q_f)) / 2.0, 0.1);
  char want[32];
  std::snprintf(want, sizeof want, "((b) %g 0", expected);
  EXPECT_NE(out.view().find(want), std::string_view::npos) << out.view() << " classic " << d_classic;
}

TEST(Fullstate, SameLayoutAsRecording) {
  const auto recorded = testing::received("match_fullstate.txt", "(fullstate ");
  ASSERT_GT(recorded.size(), 20u);
  const std::set<std::string> shapes = item_shapes(recorded);
  MatchState st = busy_state();
  st.player(Side::Left, 6).tackle_cycles = 0;
  st.player(Side::Right, 6).tackle_cycles = 0;
  st.player(Side::Right, 6).kick_cycles = 1;
  TextBuffer out;
  write_fullstate(out, st, default_params(), 9);
  const auto items = testing::top_level_items(out.view());
  ASSERT_EQ(items.size(), 6u + 22u);
  const auto rec_items = testing::top_level_items(recorded.back());
  for (std::size_t i = 0; i < 6; ++i) {
    if (i == 1) { EXPECT_EQ(items[i], "(vmode high normal)"); continue; }  // the view width word differs
    EXPECT_EQ(testing::shape(items[i]), testing::shape(rec_items[i])) << items[i];
  }
  for (const auto& it : items) EXPECT_TRUE(shapes.count(testing::shape(it))) << it;
  EXPECT_EQ(out.view().substr(0, 32), "(fullstate 123 (pmode play_on) (");
}

TEST(SeeGlobal, SameLayoutAsRecording) {
  const auto recorded = testing::received("match_see_global.txt", "(see_global ");
  ASSERT_GT(recorded.size(), 5u);
  const std::set<std::string> shapes = item_shapes(recorded);
  MatchState st = busy_state();
  st.player(Side::Right, 6).tackle_cycles = 0;
  st.player(Side::Left, 4).kick_cycles = 0;
  TextBuffer out;
  write_global_view(out, "see_global", st, default_params(), TeamNames{"HeliosL", "HeliosR"}, false);
  const auto items = testing::top_level_items(out.view());
  ASSERT_EQ(items.size(), 3u + 22u);
  for (const auto& it : items) EXPECT_TRUE(shapes.count(testing::shape(it))) << it;
  // Trainer look at the parking spot, as recorded.
  MatchState parked;
  parked.players[0] = make_player(Side::Left, 1, {-3, -37});
  out.clear();
  write_global_view(out, "ok look", parked, default_params(), TeamNames{"ProtoL", ""}, true);
  EXPECT_EQ(std::string(out.view()), "(ok look 0 ((g r) 52.5 0) ((g l) -52.5 0) ((b) 0 0 0 0) ((p \"ProtoL\" 1) -3 -37 0 0 0 0))");
  EXPECT_EQ(ball_position_name(parked, default_params()), "in_field");
  parked.ball.pos = {53.5, 0};
  EXPECT_EQ(ball_position_name(parked, default_params()), "goal_l");
  parked.ball.pos = {0, 40};
  EXPECT_EQ(ball_position_name(parked, default_params()), "out_of_field");
}

}  // namespace
}  // namespace fullback::sim::server
