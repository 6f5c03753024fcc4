#pragma once
// Builds see messages the way the server would (docs/protocol.md §6.1.3-§6.1.6, classic noise),
// from a true pose in the GLOBAL frame, for hand-made world-model tests.
#include <cmath>
#include <string_view>

#include <fullback/protocol/landmarks.h>
#include <fullback/protocol/messages.h>
#include <fullback/sdk/geom/angle.h>
#include <fullback/world/distance_interval.h>

namespace fullback::world::test {

struct TruePose {
  TruePose() = default;
  TruePose(Vec2 p, double b, double n, Vec2 v = {}) : pos(p), body(b), neck(n), vel(v) {}
  Vec2 pos;          // global
  double body = 0;   // global
  double neck = 0;
  Vec2 vel;
  double face() const { return body + neck; }
};

inline double seen_dir(const TruePose& p, Vec2 target) {
  return std::rint(normalize_deg((target - p.pos).dir_deg() - p.face()));
}

/// Adds every landmark inside the view cone (`view_angle` degrees), full form, no distchg.
inline void add_landmarks(protocol::SeeMessage& see, const TruePose& p, double view_angle, int max_count = 64) {
  for (int id = 0; id < protocol::kLandmarkCount && see.landmark_count < max_count; ++id) {
    const Vec2 f = protocol::kLandmarks[static_cast<std::size_t>(id)].pos;
    const double dir = normalize_deg((f - p.pos).dir_deg() - p.face());
    if (std::fabs(dir) >= view_angle / 2) continue;
    protocol::SeenLandmark& l = see.landmarks[static_cast<std::size_t>(see.landmark_count++)];
    l.id = static_cast<std::int8_t>(id);
    l.goal = protocol::kLandmarks[static_cast<std::size_t>(id)].goal;
    l.dist = quantize_seen_distance(f.dist(p.pos), 0.01);
    l.dir = seen_dir(p, f);
  }
}

/// Adds the first line the head direction ray hits (player inside the pitch).
inline void add_line(protocol::SeeMessage& see, const TruePose& p) {
  struct L { protocol::LineId id; bool vertical; double c; double normal; };
  const L lines[4] = {{protocol::LineId::Left, true, -52.5, 180}, {protocol::LineId::Right, true, 52.5, 0},
                      {protocol::LineId::Top, false, -34, -90}, {protocol::LineId::Bottom, false, 34, 90}};
  for (const L& l : lines) {
    const double a = normalize_deg(l.normal - p.face());
    if (std::fabs(a) >= 90) continue;
    const double perp = std::fabs((l.vertical ? p.pos.x : p.pos.y) - l.c);
    const double along = perp / std::cos(a * kDeg2Rad);
    const Vec2 hit = p.pos + Vec2::polar(along, p.face());
    if (l.vertical ? std::fabs(hit.y) > 34 : std::fabs(hit.x) > 52.5) continue;
    protocol::SeenLine& s = see.lines[static_cast<std::size_t>(see.line_count++)];
    s.id = l.id;
    s.dist = quantize_seen_distance(along, 0.01);
    s.dir = a > 0 ? std::rint(a - 90) : std::rint(a + 90);
    return;
  }
}

inline void set_ball(protocol::SeeMessage& see, const TruePose& p, Vec2 ball) {
  see.has_ball = true;
  see.ball.dist = quantize_seen_distance(ball.dist(p.pos), 0.1);
  see.ball.dir = seen_dir(p, ball);
}

inline protocol::SeenPlayer& add_player(protocol::SeeMessage& see, const TruePose& p, Vec2 pos, std::string_view team, int unum) {
  protocol::SeenPlayer& s = see.players[static_cast<std::size_t>(see.player_count++)];
  s = protocol::SeenPlayer{};
  s.team = team;
  s.unum = unum;
  s.dist = quantize_seen_distance(pos.dist(p.pos), 0.1);
  s.dir = seen_dir(p, pos);
  return s;
}

/// A full see: landmarks, line, optional ball.
inline protocol::SeeMessage make_see(int time, const TruePose& p, double view_angle = 120) {
  protocol::SeeMessage see;
  see.time = time;
  add_landmarks(see, p, view_angle);
  add_line(see, p);
  return see;
}

inline protocol::SenseBodyMessage make_sense_body(int time, const TruePose& p) {
  protocol::SenseBodyMessage sb;
  sb.time = time;
  sb.stamina = 8000;
  sb.effort = 1;
  sb.capacity = 130600;
  sb.speed = std::rint(p.vel.length() / 0.01) * 0.01;
  sb.speed_dir = std::trunc(normalize_deg(p.vel.dir_deg() - p.face()));
  sb.neck = std::trunc(p.neck);
  return sb;
}

}  // namespace fullback::world::test
