#include <fullback/experiment/kick_contests.h>

#include <gtest/gtest.h>

#include "synthetic_rcg.h"

namespace fullback::experiment {
namespace {

using match::testing::FakePlayer;
using match::testing::SyntheticRcg;

// Left 7 and right 4 both at the ball at (0, 0).
SyntheticRcg duel() {
  SyntheticRcg g;
  g.players = {FakePlayer{'l', 7, -0.5, 0}, FakePlayer{'r', 4, 0.5, 0}, FakePlayer{'l', 9, -20, 5}};
  g.playmode("play_on");
  return g;
}

TEST(KickContests, BothSidesKickingInOneStepIsAContestWonByTheNextSoleKicker) {
  SyntheticRcg g = duel();
  g.show(0, 0, 0, 0);
  ++g.players[0].kicks;
  ++g.players[1].kicks;
  g.show(0.3, 0, 0.3, 0);       // both kicked: a contest
  g.players[1].x = 0.8;         // right 4 follows the ball and kicks it alone
  g.show(0.3, 0, 0, 0);
  ++g.players[1].kicks;
  g.show(1.5, 0, 1.2, 0);
  const auto r = count_kick_contests_text(g.text());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.stats.contests, 1);
  EXPECT_EQ(r.stats.won[1], 1);
  EXPECT_EQ(r.stats.won[0], 0);
  EXPECT_EQ(r.stats.undecided(), 0);
}

TEST(KickContests, OneSideKickingIsNoContestAndAKickOutOfReachDoesNotCount) {
  SyntheticRcg g = duel();
  g.show(0, 0, 0, 0);
  ++g.players[0].kicks;
  ++g.players[2].kicks;         // left 9 is 20 m away: its kick counter rose, it did not touch the ball
  g.show(0.5, 0, 0.5, 0);
  g.show(1.0, 0, 0.47, 0);
  ++g.players[0].kicks;
  g.players[1].x = 30;          // right 4 far away now: its kick is a miss
  ++g.players[1].kicks;
  g.show(1.4, 0, 0.4, 0);
  EXPECT_EQ(count_kick_contests_text(g.text()).stats.contests, 0);
}

TEST(KickContests, AStoppageLeavesTheContestUndecided) {
  SyntheticRcg g = duel();
  g.show(0, 0, 0, 0);
  ++g.players[0].kicks;
  ++g.players[1].kicks;
  g.show(0.1, 0, 0.1, 0);
  g.playmode("foul_charge_l");
  g.show(0.1, 0, 0, 0);
  ++g.players[0].kicks;
  g.show(1.1, 0, 1.0, 0);       // the free kick is not the duel's outcome
  const auto r = count_kick_contests_text(g.text());
  EXPECT_EQ(r.stats.contests, 1);
  EXPECT_EQ(r.stats.undecided(), 1);
}

TEST(KickContests, MissingFileIsAnError) {
  const auto r = count_kick_contests("/nonexistent/x.rcg");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("/nonexistent/x.rcg"), std::string::npos);
}

}  // namespace
}  // namespace fullback::experiment
