#pragma once
// Builds small ULG6 game logs in the tests: a few players and a ball, in the exact line format
// rcssserver writes, so a shot or a pass can be staged cycle by cycle.
#include <cstdio>
#include <string>
#include <vector>

namespace fullback::match::testing {

struct FakePlayer {
  char side = 'l';
  int unum = 1;
  double x = 0, y = 0;
  int kicks = 0;   ///< kick counter
  int type = 0;
};

class SyntheticRcg {
 public:
  SyntheticRcg() {
    text_ = "ULG6\n(server_param (ball_decay 0.94)(ball_rand 0.05)(ball_size 0.085)(goal_width 14.02)"
            "(kickable_margin 0.7)(player_size 0.3))\n(player_type (id 0)(player_size 0.3)(kickable_margin 0.7))\n"
            "(team 1 Ours Theirs 0 0)\n";
  }

  SyntheticRcg& playmode(const char* mode) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(playmode %d %s)\n", time_, mode);
    text_ += buf;
    return *this;
  }

  /// One show at the current time, then the clock advances.
  SyntheticRcg& show(double bx, double by, double bvx, double bvy) {
    char buf[512];
    std::snprintf(buf, sizeof buf, "(show %d ((b) %g %g %g %g)", time_, bx, by, bvx, bvy);
    text_ += buf;
    for (const FakePlayer& p : players) {
      std::snprintf(buf, sizeof buf,
                    " ((%c %d) %d 0x1 %g %g 0 0 0 0 (v h 90) (fp 0 0) (s 8000 1 1 130600) (c %d 0 0 0 0 0 0 0 0 0 0 0))",
                    p.side, p.unum, p.type, p.x, p.y, p.kicks);
      text_ += buf;
    }
    text_ += ")\n";
    ++time_;
    return *this;
  }

  /// The ball at rest at (x, y), then a kick from there: the next show has the ball one step on
  /// with velocity (vx, vy) after decay, and the kicker's counter one higher.
  SyntheticRcg& kick(std::size_t kicker, double x, double y, double vx, double vy, bool count = true) {
    show(x, y, 0, 0);
    if (count) ++players[kicker].kicks;
    return show(x + vx, y + vy, vx * 0.94, vy * 0.94);
  }

  const std::string& text() const { return text_; }

  std::vector<FakePlayer> players;

 private:
  std::string text_;
  int time_ = 1;
};

}  // namespace fullback::match::testing
