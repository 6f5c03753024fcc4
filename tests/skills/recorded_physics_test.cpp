// The physics helpers against real rcssserver 19.0.0 steps (noise off), recorded in
// tests/data/skills/physics_steps.tsv (made by make_physics_steps.py from the server recordings).
#include <fullback/sdk/geom/angle.h>
#include <fullback/sdk/skills/physics.h>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fullback::skills {
namespace {

struct Step {
  std::string file, cmd;
  int step = 0;
  double a1 = 0, a2 = 0;
  double s[9]{};  // player x y vx vy body, ball x y vx vy
  double n[9]{};  // the same one step later
};

std::vector<Step> load() {
  std::vector<Step> out;
  std::ifstream in(std::string(FULLBACK_SKILLS_DATA) + "/physics_steps.tsv");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    Step st;
    ls >> st.file >> st.step >> st.cmd >> st.a1 >> st.a2;
    for (double& v : st.s) ls >> v;
    for (double& v : st.n) ls >> v;
    if (ls) out.push_back(st);
  }
  return out;
}

/// The server prints 6 significant digits.
double tol(double v) { return 2e-5 + 1e-5 * std::fabs(v); }

TEST(RecordedPhysics, KickDashAndTurnPredictTheNextStep) {
  const std::vector<Step> steps = load();
  ASSERT_GE(steps.size(), 250u) << "missing " << FULLBACK_SKILLS_DATA << "/physics_steps.tsv";
  const ServerParams sp;
  const PlayerType type;
  int kicks = 0, dashes = 0, turns = 0;
  for (const Step& st : steps) {
    const Vec2 ppos{st.s[0], st.s[1]}, pvel{st.s[2], st.s[3]};
    const Vec2 bpos{st.s[5], st.s[6]}, bvel{st.s[7], st.s[8]};
    double body = st.s[4];
    Vec2 paccel, baccel;
    if (st.cmd == "kick") {
      const double rate = kick_power_rate(sp, type, to_body_frame(bpos, ppos, body));
      const double power = std::clamp(st.a1, sp.minpower, sp.maxpower);
      baccel = Vec2::polar(rate * power, body + std::clamp(st.a2, sp.minmoment, sp.maxmoment));
      ++kicks;
    } else if (st.cmd == "dash") {
      paccel = dash_accel(sp, type, body, st.a1, st.a2, 1.0);
      ++dashes;
    } else {
      body = normalize_deg(body + turn_angle_for_moment(sp, type, st.a1, pvel.length()));
      ++turns;
    }
    // Speeds are clipped only when something accelerated the object (docs/physics.md §3).
    const Vec2 pv = paccel.length2() > 0 ? player_velocity_after_accel(sp, type, pvel, paccel) : pvel;
    const Vec2 bv = baccel.length2() > 0 ? ball_velocity_after_kick(sp, bvel, baccel) : bvel;
    const Vec2 np = ppos + pv, nb = bpos + bv;
    const Vec2 npv = pv * type.player_decay, nbv = bv * sp.ball_decay;
    const std::string where = st.file + " step " + std::to_string(st.step) + " " + st.cmd;
    EXPECT_NEAR(np.x, st.n[0], tol(np.x)) << where;
    EXPECT_NEAR(np.y, st.n[1], tol(np.y)) << where;
    EXPECT_NEAR(npv.x, st.n[2], tol(npv.x)) << where;
    EXPECT_NEAR(npv.y, st.n[3], tol(npv.y)) << where;
    // Turns divide by 1 + 5|v| with |v| from 6-digit prints: allow 1e-3 degrees.
    EXPECT_NEAR(angle_diff_deg(body, st.n[4]), 0.0, 1e-3) << where;
    EXPECT_NEAR(nb.x, st.n[5], tol(nb.x)) << where;
    EXPECT_NEAR(nb.y, st.n[6], tol(nb.y)) << where;
    EXPECT_NEAR(nbv.x, st.n[7], tol(nbv.x)) << where;
    EXPECT_NEAR(nbv.y, st.n[8], tol(nbv.y)) << where;
  }
  EXPECT_GE(kicks, 15);
  EXPECT_GE(dashes, 200);
  EXPECT_GE(turns, 25);
}

}  // namespace
}  // namespace fullback::skills
