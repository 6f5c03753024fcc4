#pragma once
// Stages a match cycle by cycle for the analysis tests: a ball that moves as rcssserver's
// (decay 0.94, no noise) and players whose kick counters go up when they kick, written as a
// ULG6 log through the match tests' SyntheticRcg.
#include <cmath>
#include <cstddef>

#include "../match/synthetic_rcg.h"

namespace fullback::analysis::testing {

class StagedMatch {
 public:
  /// Adds a player; returns its index for kick() and roll_to().
  std::size_t add(char side, int unum, double x, double y) {
    rcg.players.push_back({side, unum, x, y, 0, 0});
    return rcg.players.size() - 1;
  }
  void place_ball(double x, double y) { bx_ = x, by_ = y, vx_ = vy_ = 0; }
  void playmode(const char* mode) { rcg.playmode(mode); }

  /// One cycle of free ball movement, then a show.
  void idle(int cycles = 1) {
    for (int i = 0; i < cycles; ++i) {
      bx_ += vx_, by_ += vy_, vx_ *= 0.94, vy_ *= 0.94;
      rcg.show(bx_, by_, vx_, vy_);
    }
  }
  /// The show before a kick (the ball where it is now), without moving it.
  void hold() { rcg.show(bx_, by_, vx_, vy_); }
  /// Player `p` kicks: the next show has its counter up and the ball one step on with (vx, vy).
  void kick(std::size_t p, double vx, double vy) {
    ++rcg.players[p].kicks;
    bx_ += vx, by_ += vy, vx_ = vx * 0.94, vy_ = vy * 0.94;
    rcg.show(bx_, by_, vx_, vy_);
  }
  /// Rolls the ball until it is within kicking range of player `p` (at most 80 cycles).
  bool roll_to(std::size_t p) {
    for (int i = 0; i < 80; ++i) {
      if (std::hypot(rcg.players[p].x - bx_, rcg.players[p].y - by_) < 1.0) return true;
      idle();
    }
    return false;
  }
  /// Moves player `p` next to the ball (a dribbler keeping up with it).
  void follow(std::size_t p) { rcg.players[p].x = bx_ + 0.3, rcg.players[p].y = by_; }
  double ball_x() const { return bx_; }
  double ball_y() const { return by_; }

  match::testing::SyntheticRcg rcg;

 private:
  double bx_ = 0, by_ = 0, vx_ = 0, vy_ = 0;
};

}  // namespace fullback::analysis::testing
