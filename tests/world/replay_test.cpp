// Replays recorded real server traffic (see + sense_body of left player 10, with the
// fullstate of the same cycles as truth) through the world model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <string>

#include <fullback/protocol/landmarks.h>
#include <fullback/sdk/geom/angle.h>
#include <fullback/wm_accuracy/accuracy_summary.h>
#include <fullback/wm_accuracy/replayer.h>
#include <fullback/world/accuracy_recorder.h>

namespace fullback {
namespace {

const char* kTranscript = FULLBACK_WORLD_TEST_DATA "/synch_fullstate_l10_t0-399.txt";

std::unique_ptr<wm_accuracy::Transcript> load() {
  std::string error;
  auto t = wm_accuracy::load_transcript(kTranscript, error);
  EXPECT_TRUE(t) << error;
  return t;
}

struct Collected {
  std::vector<world::AccuracyRow> rows;
  std::vector<Vec2> self_pos;
  std::vector<Vec2> ball_pos;
};

Collected run(const wm_accuracy::Transcript& t, bool play_on_only) {
  Collected c;
  wm_accuracy::Replayer r(t);
  std::array<world::AccuracyRow, 2 + kMaxPlayers + 1> rows{};
  while (r.step()) {
    c.self_pos.push_back(r.wm().state().self.pos);
    c.ball_pos.push_back(r.wm().state().ball.pos);
    if (!r.cycle().has_fullstate || !r.wm().state().valid) continue;
    if (play_on_only && r.fwm().state().play_mode != PlayMode::PlayOn) continue;
    const int n = world::compare_world_states(r.wm().state(), r.fwm().state(), r.cycle().has_see, rows);
    c.rows.insert(c.rows.end(), rows.begin(), rows.begin() + n);
  }
  return c;
}

TEST(WorldReplay, TranscriptDecodes) {
  auto t = load();
  ASSERT_TRUE(t);
  EXPECT_EQ(t->side, Side::Left);
  EXPECT_EQ(t->unum, 10);
  EXPECT_EQ(t->team_name, "HeliosL");
  EXPECT_EQ(t->decode_errors, 0);
  EXPECT_GT(t->cycles.size(), 400u);
  EXPECT_EQ(t->params.type_count, 18);
}

TEST(WorldReplay, SelfBodySensorsMatchTheFullstate) {
  auto t = load();
  ASSERT_TRUE(t);
  wm_accuracy::Replayer r(*t);
  int n = 0, stamina_ok = 0, recovery_ok = 0, neck_ok = 0;
  while (r.step()) {
    if (!r.fwm().has_data() || !r.cycle().has_fullstate) continue;
    const SelfInfo& w = r.wm().state().self;
    const SelfInfo& f = r.fwm().state().self;
    ++n;
    stamina_ok += std::fabs(w.stamina - f.stamina) < 0.01 && std::fabs(w.effort - f.effort) < 1e-4;
    recovery_ok += std::fabs(w.recovery - f.recovery) < 1e-3;
    neck_ok += std::fabs(w.neck - f.neck) < 0.6;
  }
  ASSERT_GT(n, 400);
  EXPECT_EQ(stamina_ok, n);
  EXPECT_GT(recovery_ok, n * 95 / 100);
  EXPECT_GT(neck_ok, n * 95 / 100);
}

TEST(WorldReplay, AccuracyAgainstFullstateInPlayOn) {
  auto t = load();
  ASSERT_TRUE(t);
  const Collected c = run(*t, true);
  const wm_accuracy::AccuracySummary s = wm_accuracy::summarize(c.rows);
  ASSERT_GT(s.cycles, 200u);
  // Measured on this data (play_on, 304 cycles): self 0.024 / p95 0.052 m, body 0.22 deg,
  // ball 0.09 m at 0-10 m, ball seen at 10-20 m 0.34 m, players seen 0.16 m (0-10) and
  // 0.33 m (10-20). The bounds leave ~25% headroom and sit below what librcsc reaches
  // (self 0.044 / 0.110 m, body 0.65 deg, ball 0.26 / 0.48 m, players 0.19 / 0.42 m).
  EXPECT_LT(s.self_pos.mean, 0.032);
  EXPECT_LT(s.self_pos.p95, 0.070);
  EXPECT_LT(s.self_body.mean, 0.30);
  EXPECT_LT(s.self_vel.mean, 0.005);
  EXPECT_LT(s.ball_pos[0].mean, 0.12);
  EXPECT_LT(s.ball_pos_seen[1].mean, 0.43);
  EXPECT_LT(s.player_pos_seen[0].mean, 0.19);
  EXPECT_LT(s.player_pos_seen[1].mean, 0.40);
  EXPECT_GT(s.player_coverage[1], 0.95);
}

TEST(WorldReplay, GoalieCatchAndHeldBall) {
  std::string error;
  auto t = wm_accuracy::load_transcript(FULLBACK_WORLD_TEST_DATA "/synch_fullstate_l1_goalie_t225-274.txt", error);
  ASSERT_TRUE(t) << error;
  EXPECT_TRUE(t->goalie);
  wm_accuracy::Replayer r(*t);
  double catch_at_240 = -1;
  int held = 0;
  double held_err = 0;
  while (r.step()) {
    const WorldState& w = r.wm().state();
    const WorldState& f = r.fwm().state();
    if (!r.fwm().has_data()) continue;
    if (w.time == 240 && catch_at_240 < 0) catch_at_240 = w.self.catch_probability;  // the goalie sent (catch) here
    if (f.play_mode == PlayMode::GoalieCatchBall_l) {
      ++held;
      held_err += w.ball.pos.dist(f.ball.pos);
    }
  }
  EXPECT_GT(catch_at_240, 0.9);
  ASSERT_GT(held, 5);
  EXPECT_LT(held_err / held, 0.1);  // the ball follows the goalie, also through its (move)
}

// ---- the same match seen from the right side -------------------------------------------
std::string_view mirror_referee_text(std::string_view text, std::deque<std::string>& store) {
  std::string s(text);
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    if (s[i] == '_' && (s[i + 1] == 'l' || s[i + 1] == 'r') && (i + 2 == s.size() || s[i + 2] == '_')) {
      s[i + 1] = s[i + 1] == 'l' ? 'r' : 'l';
    }
  }
  store.push_back(std::move(s));
  return store.back();
}

PlayMode mirror_mode(PlayMode m) {
  const std::string_view n = play_mode_name(m);
  if (n.size() > 2 && n[n.size() - 2] == '_' && (n.back() == 'l' || n.back() == 'r')) {
    std::string s(n);
    s.back() = s.back() == 'l' ? 'r' : 'l';
    if (const auto p = parse_play_mode(s)) return *p;
  }
  return m;
}

void mirror_to_right(wm_accuracy::Transcript& t, std::deque<std::string>& store) {
  std::array<std::int8_t, protocol::kLandmarkCount> flip{};
  for (int i = 0; i < protocol::kLandmarkCount; ++i)
    for (int j = 0; j < protocol::kLandmarkCount; ++j)
      if (protocol::kLandmarks[static_cast<std::size_t>(j)].pos == -protocol::kLandmarks[static_cast<std::size_t>(i)].pos)
        flip[static_cast<std::size_t>(i)] = static_cast<std::int8_t>(j);
  t.side = Side::Right;
  for (auto& c : t.cycles) {
    for (int i = 0; i < c.see.landmark_count; ++i) {
      auto& l = c.see.landmarks[static_cast<std::size_t>(i)];
      if (l.id >= 0) l.id = flip[static_cast<std::size_t>(l.id)];
    }
    for (int i = 0; i < c.see.line_count; ++i) {
      auto& l = c.see.lines[static_cast<std::size_t>(i)];
      using L = protocol::LineId;
      l.id = l.id == L::Left ? L::Right : l.id == L::Right ? L::Left : l.id == L::Top ? L::Bottom : L::Top;
    }
    auto& fs = c.fullstate;
    fs.play_mode = mirror_mode(fs.play_mode);
    fs.ball_x = -fs.ball_x; fs.ball_y = -fs.ball_y; fs.ball_vx = -fs.ball_vx; fs.ball_vy = -fs.ball_vy;
    for (int i = 0; i < fs.player_count; ++i) {
      auto& p = fs.players[static_cast<std::size_t>(i)];
      p.side = opposite(p.side);
      p.x = -p.x; p.y = -p.y; p.vx = -p.vx; p.vy = -p.vy;
      p.body = normalize_deg(p.body + 180.0);
    }
    for (auto& h : c.hears) {
      if (h.sender == protocol::HearMessage::Sender::Referee) h.text = mirror_referee_text(h.text, store);
      if (h.has_play_mode) h.play_mode = mirror_mode(h.play_mode);
    }
  }
}

TEST(WorldReplay, RightSideGivesTheSameOwnFrameEstimates) {
  auto left = load();
  ASSERT_TRUE(left);
  wm_accuracy::Transcript right = *left;  // message views still point into left->text
  std::deque<std::string> store;
  mirror_to_right(right, store);
  const Collected a = run(*left, false);
  const Collected b = run(right, false);
  ASSERT_EQ(a.self_pos.size(), b.self_pos.size());
  std::size_t close = 0;
  for (std::size_t i = 0; i < a.self_pos.size(); ++i) close += a.self_pos[i].dist(b.self_pos[i]) < 1e-3;
  EXPECT_GT(close, a.self_pos.size() * 99 / 100);
  const wm_accuracy::AccuracySummary sa = wm_accuracy::summarize(a.rows);
  const wm_accuracy::AccuracySummary sb = wm_accuracy::summarize(b.rows);
  EXPECT_NEAR(sa.self_pos_seen.mean, sb.self_pos_seen.mean, 1e-3);
  EXPECT_NEAR(sa.ball_pos[0].mean, sb.ball_pos[0].mean, 0.02);
  EXPECT_EQ(sa.self_pos.n, sb.self_pos.n);
}

}  // namespace
}  // namespace fullback
