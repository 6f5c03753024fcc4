#include <fullback/world/team_talk.h>

#include <limits>
#include <optional>
#include <variant>

#include <fullback/world/kick_model.h>

namespace fullback::world {
namespace {

bool moves_ball_unpredictably(const BodyCommand& b) {
  return std::holds_alternative<Tackle>(b) || std::holds_alternative<Catch>(b);
}

constexpr double kHolderDist = 1.2;   // m: a player this near the ball has it at his feet
constexpr double kThreatDist = 30.0;  // m: opponents farther from the ball are not reported

bool identified(const PlayerInfo& p, Side our_side) {
  return p.unum >= 1 && p.unum <= 11 && (p.side == our_side || p.side == opposite(our_side));
}

/// Teammates (known within 20 cycles) nearer the ball than self.
int nearer_teammates(const WorldState& ws) {
  const double mine = ws.self.pos.dist(ws.ball.pos);
  int n = 0;
  for (int i = 0; i < ws.player_count; ++i) {
    const PlayerInfo& p = ws.players[static_cast<std::size_t>(i)];
    if (p.side == ws.self.side && p.pos_count <= 20 && p.pos.dist(ws.ball.pos) < mine) ++n;
  }
  return n;
}

/// A teammate seen now with the ball within his kickable area.
bool teammate_holds_ball(const WorldState& ws) {
  for (int i = 0; i < ws.player_count; ++i) {
    const PlayerInfo& p = ws.players[static_cast<std::size_t>(i)];
    if (p.side == ws.self.side && p.pos_count == 0 && p.dist_from_ball < kHolderDist) return true;
  }
  return false;
}

/// The two identified players seen now nearest the ball (of `only` when set), from `min_dist`
/// to `max_dist` from it; -1 for none.
void nearest_to_ball(const WorldState& ws, std::optional<Side> only, double min_dist, double max_dist, int& first,
                     int& second) {
  first = second = -1;
  for (int i = 0; i < ws.player_count; ++i) {
    const PlayerInfo& p = ws.players[static_cast<std::size_t>(i)];
    if (p.pos_count != 0 || !identified(p, ws.self.side) || (only && p.side != *only)) continue;
    if (p.dist_from_ball < min_dist || p.dist_from_ball > max_dist) continue;
    if (first < 0 || p.dist_from_ball < ws.players[static_cast<std::size_t>(first)].dist_from_ball) {
      second = first;
      first = i;
    } else if (second < 0 || p.dist_from_ball < ws.players[static_cast<std::size_t>(second)].dist_from_ball) {
      second = i;
    }
  }
}

std::optional<protocol::TeamMessageText> players_message(const WorldState& ws, int first, int second) {
  if (first < 0) return std::nullopt;
  if (second < 0) second = first;
  protocol::TeamMessage m;
  m.kind = protocol::TeamMessage::Kind::Players;
  const int picks[2] = {first, second};
  for (int k = 0; k < 2; ++k) {
    const PlayerInfo& p = ws.players[static_cast<std::size_t>(picks[k])];
    protocol::HeardPlayer& h = m.players[static_cast<std::size_t>(k)];
    h.ours = p.side == ws.self.side;
    h.unum = p.unum;
    h.pos = p.pos;
    h.age = 0;
  }
  return protocol::encode_team_message(m);
}

}  // namespace

std::optional<protocol::TeamMessageText> compose_team_message(const WorldState& ws, const CommandSet& decided) {
  if (!ws.valid || ws.self.unum < 1 || ws.self.unum > 11 || ws.self.side == Side::Neutral) return std::nullopt;
  // A teammate has the ball at his feet: he sees it himself; what he lacks is who is coming.
  // Their players seen now nearest the ball beyond the visible distance (nearer ones he senses
  // whatever his face): the interceptors of most of our cut-out passes were unknown to the
  // holder (tools/pass_losses.py).
  if (ws.ball.pos_count == 0 && !std::holds_alternative<Kick>(decided.body) && teammate_holds_ball(ws) && ws.params) {
    int first = -1, second = -1;
    nearest_to_ball(ws, opposite(ws.self.side), ws.params->server.visible_distance, kThreatDist, first, second);
    if (auto said = players_message(ws, first, second)) return said;
  }
  protocol::TeamMessage m;
  if (ws.ball.pos_count == 0 && !moves_ball_unpredictably(decided.body)) {
    m.kind = protocol::TeamMessage::Kind::Ball;
    m.ball.pos = ws.ball.pos;
    m.ball.vel = ws.ball.vel;
    // Kicking: the velocity the kick gives the ball, which the listeners' step then applies.
    if (const Kick* k = std::get_if<Kick>(&decided.body); k && ws.params) {
      if (const auto v = kicked_ball_velocity(ws.ball.pos, ws.ball.vel, ws.self.pos, ws.self.body, *k,
                                              ws.params->type(ws.self.type_id), ws.params->server)) {
        m.ball.vel = *v;
      }
    }
    m.ball.age = 0;
    m.ball.speaker_pos = ws.self.pos;
    return protocol::encode_team_message(m);
  }
  // Players only from those nobody listens to first (not the two of us nearest the ball), and
  // each on every third cycle: a listener whose first choice is silent takes a random speaker,
  // and the ball seen by another one matters more than players.
  if (!ws.ball.pos_valid() || nearer_teammates(ws) < 2 || (ws.time + ws.self.unum) % 3 != 0) return std::nullopt;
  // The two identified players seen now that are nearest the ball.
  int first = -1, second = -1;
  nearest_to_ball(ws, std::nullopt, 0.0, std::numeric_limits<double>::infinity(), first, second);
  return players_message(ws, first, second);
}

int attention_target(const WorldState& ws) {
  if (!ws.ball.pos_valid()) return 0;
  int best = 0;
  double best_d = 0;
  for (int i = 0; i < ws.player_count; ++i) {
    const PlayerInfo& p = ws.players[static_cast<std::size_t>(i)];
    if (p.side != ws.self.side || p.unum < 1 || p.unum > 11 || p.unum == ws.self.unum || p.pos_count > 20) continue;
    const double d = p.pos.dist(ws.ball.pos);
    if (best == 0 || d < best_d) {
      best = p.unum;
      best_d = d;
    }
  }
  return best;
}

}  // namespace fullback::world
