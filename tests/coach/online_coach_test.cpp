// The coach's message handling and decisions, fed with recorded and synthetic server messages.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

#include <fullback/coach/online_coach.h>

#include "coach_test_util.h"

namespace fullback::coach {
namespace {

using protocol::MessageType;

CoachSettings helios_like(std::string team) {
  CoachSettings s = default_settings(std::move(team));
  for (int u = 2; u <= 11; ++u) s.choice.want[static_cast<std::size_t>(u)] = TypeWant::Speed;
  s.choice.order = {1, 11, 2, 3, 10, 9, 6, 4, 5, 7, 8};
  return s;
}

// Feeds server messages to a coach, collecting what it decides after each one.
struct Driver {
  OnlineCoach coach;
  protocol::Decoder decoder;
  std::vector<TypeRequest> requests;

  explicit Driver(CoachSettings s) : coach(std::move(s)) {}
  MessageType feed(const std::string& text) {
    const MessageType t = decoder.decode(text);
    coach.on_message(t, decoder);
    for (const auto& r : coach.decide()) requests.push_back(r);
    return t;
  }
  void feed_start(const std::string& transcript, const std::string& until = "(see_global") {
    for (const auto& l : test::read_lines(transcript)) {
      if (!l.from_server) continue;
      if (l.text.rfind(until, 0) == 0) break;
      feed(l.text);
    }
  }
  // Answers every outstanding request as the server would if it accepted them all (fullback-sim order).
  void accept_all() {
    const auto asked = requests;
    requests.clear();
    for (const auto& r : asked) {
      feed("(ok change_player_type " + std::to_string(r.unum) + " " + std::to_string(r.type) + ")");
      feed("(change_player_type " + std::to_string(r.unum) + " " + std::to_string(r.type) + ")");
    }
  }
};

std::string see_global(int time, const std::string& team, const std::map<int, std::pair<double, double>>& at) {
  std::string s = "(see_global " + std::to_string(time) + " ((g r) 52.5 0) ((g l) -52.5 0) ((b) 0 0 0 0)";
  for (const auto& [u, xy] : at)
    s += " ((p \"" + team + "\" " + std::to_string(u) + (u == 1 ? " goalie" : "") + ") " + std::to_string(xy.first) + " " +
         std::to_string(xy.second) + " 0 0 0 0)";
  return s + ")";
}

TEST(OnlineCoach, ReplaysHeliosBaseStartAndAsksExactlyWhatHeliosAsked) {
  Driver d(helios_like("HeliosL"));
  std::vector<std::pair<int, int>> sent;
  for (const auto& l : test::read_lines("helios_coach_start.txt")) {
    if (l.from_server) {
      d.feed(l.text);
    } else {
      int u = 0, t = 0;
      if (std::sscanf(l.text.c_str(), "(change_player_type %d %d)", &u, &t) == 2) sent.emplace_back(u, t);
    }
  }
  ASSERT_TRUE(d.coach.ready());
  EXPECT_EQ(d.coach.side(), Side::Left);
  ASSERT_EQ(d.requests.size(), sent.size());  // once each, although decide() ran after every message
  for (std::size_t i = 0; i < sent.size(); ++i) {
    EXPECT_EQ(d.requests[i].unum, sent[i].first);
    EXPECT_EQ(d.requests[i].type, sent[i].second);
  }
  // The recorded answers (broadcast first, then ok) were all accepted, one line per change.
  const auto lines = d.coach.take_lines();
  ASSERT_EQ(lines.size(), 11u);
  EXPECT_NE(lines[1].find("player 11 (forward, wants speed) -> type 7"), std::string::npos) << lines[1];
  EXPECT_NE(lines[1].find("accepted (ok change_player_type 11 7)"), std::string::npos) << lines[1];
  EXPECT_EQ(d.coach.accepted(), 11);
  for (const auto& [u, t] : sent) EXPECT_EQ(d.coach.ledger().type_of(u), t);
}

TEST(OnlineCoach, AsksOnlyForPlayersOnTheFieldOnceItSeesThem) {
  Driver d(default_settings("ProtoL"));
  d.feed_start("v19_olcoach.txt", "(ok eye on)");
  // Before the first see_global it asks for everyone (the server refuses the absent).
  EXPECT_EQ(d.requests.size(), 11u);
  const auto plan = d.coach.plan();
  d.requests.clear();
  for (int u = 1; u <= 11; ++u) {
    if (u == 1) {
      d.feed("(ok change_player_type 1 " + std::to_string(plan[1]) + ")");
    } else {
      d.feed("(warning no_such_player)");
    }
  }
  EXPECT_EQ(d.coach.refused(), 10);
  EXPECT_TRUE(d.requests.empty());
  d.feed(see_global(0, "ProtoL", {{1, {-50, 0}}, {2, {-6, -37}}, {3, {-9, -37}}}));
  ASSERT_EQ(d.requests.size(), 2u);  // player 1 already has his type
  std::set<int> asked;
  for (const auto& r : d.requests) {
    asked.insert(r.unum);
    EXPECT_EQ(r.type, plan[static_cast<std::size_t>(r.unum)]);
  }
  EXPECT_EQ(asked, (std::set<int>{2, 3}));
  d.accept_all();
  d.feed(see_global(0, "ProtoL", {{1, {-50, 0}}, {2, {-6, -37}}, {3, {-9, -37}}}));
  EXPECT_TRUE(d.requests.empty());
}

TEST(OnlineCoach, RefusedAssignmentIsNotAskedAgain) {
  Driver d(default_settings("ProtoL"));
  d.feed_start("v19_olcoach.txt", "(ok eye on)");
  ASSERT_EQ(d.requests.size(), 11u);
  d.requests.clear();
  d.feed("(warning max_of_that_type_on_field)");  // answers the first request (the goalie's)
  d.feed("(error out_of_range_player_type)");
  for (int i = 0; i < 3; ++i) d.feed(see_global(0, "ProtoL", {{1, {-50, 0}}, {2, {-6, -37}}}));
  EXPECT_TRUE(d.requests.empty());
  const auto lines = d.coach.take_lines();
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NE(lines[0].find("refused (max_of_that_type_on_field)"), std::string::npos) << lines[0];
}

TEST(OnlineCoach, TiredPlayersAreSubstitutedAtAGoalWithinSubsMax) {
  CoachSettings s = default_settings("ProtoL");
  s.tired_distance = 50;
  s.substitute_from_cycle = 0;
  Driver d(s);
  d.feed_start("v19_olcoach.txt", "(ok eye on)");
  std::map<int, std::pair<double, double>> at;
  for (int u = 1; u <= 11; ++u) at[u] = {-40.0 + u, 0.0};
  d.feed(see_global(0, "ProtoL", at));
  d.accept_all();
  d.feed("(hear 0 referee kick_off_l)");
  d.feed("(hear 1 referee play_on)");
  // Players 2..6 run 1.5 m a cycle for 60 cycles (90 m), the rest stand.
  for (int t = 1; t <= 60; ++t) {
    for (int u = 2; u <= 6; ++u) at[u].first += 1.5;
    d.feed(see_global(t, "ProtoL", at));
  }
  EXPECT_NEAR(d.coach.distance_run(4), 90.0, 1e-6);  // 60 steps of 1.5 m between consecutive cycles
  EXPECT_EQ(d.coach.distance_run(8), 0.0);
  EXPECT_TRUE(d.requests.empty());  // no substitutions in play_on
  d.feed("(hear 60 referee goal_l_1)");
  ASSERT_EQ(d.requests.size(), 3u);  // subs_max
  std::set<int> types;
  for (const auto& r : d.requests) {
    EXPECT_TRUE(r.tired);
    EXPECT_GE(r.unum, 2);
    EXPECT_LE(r.unum, 6);
    EXPECT_TRUE(types.insert(r.type).second);
    for (int u = 1; u <= 11; ++u) EXPECT_NE(r.type, d.coach.plan()[static_cast<std::size_t>(u)]) << "type used at kick-off";
  }
  d.accept_all();
  EXPECT_EQ(d.coach.ledger().subs_left(), 0);
  EXPECT_EQ(d.coach.distance_run(2), 0.0);  // equally tired: the lower numbers went first
  EXPECT_GT(d.coach.distance_run(5), 80.0);
  d.feed("(hear 60 referee kick_off_r)");
  d.feed(see_global(60, "ProtoL", at));
  EXPECT_TRUE(d.requests.empty());  // nothing left to spend
}

TEST(OnlineCoach, TimeOverEndsTheGame) {
  Driver d(default_settings("ProtoL"));
  d.feed_start("v19_olcoach.txt", "(ok eye on)");
  EXPECT_FALSE(d.coach.game_over());
  d.feed("(hear 6000 referee time_over)");
  EXPECT_TRUE(d.coach.game_over());
  d.requests.clear();
  EXPECT_TRUE(d.coach.decide().empty());
}

TEST(OnlineCoach, GarbageAndTruncatedMessagesNeverCrashNorBreakTheLimits) {
  std::mt19937 rng(7);
  const auto lines = test::read_lines("v19_olcoach.txt");
  for (int round = 0; round < 200; ++round) {
    Driver d(default_settings("ProtoL"));
    for (const auto& l : lines) {
      if (!l.from_server) continue;
      std::string text = l.text;
      const int what = static_cast<int>(rng() % 10);
      if (what == 0) text = text.substr(0, rng() % (text.size() + 1));                   // truncated
      else if (what == 1 && !text.empty()) text[rng() % text.size()] = static_cast<char>(rng() % 256);  // flipped byte
      else if (what == 2) text = "(change_player_type " + std::to_string(static_cast<int>(rng() % 40) - 10) + " " +
                                 std::to_string(static_cast<int>(rng() % 40) - 10) + ")";
      d.feed(text);
    }
    for (const auto& r : d.requests) {
      EXPECT_GE(r.unum, 1);
      EXPECT_LE(r.unum, 11);
      EXPECT_GE(r.type, 0);
      EXPECT_LT(r.type, 18);
    }
  }
}

TEST(OnlineCoach, CommandText) {
  EXPECT_EQ(OnlineCoach::command({7, 12, false}), "(change_player_type 7 12)");
}

}  // namespace
}  // namespace fullback::coach
