#include <fullback/world/fullstate_world_model.h>

#include <fullback/sdk/geom/angle.h>
#include <fullback/world/derived_state.h>

namespace fullback::world {

FullstateWorldModel::FullstateWorldModel(const GameParams& params) : params_(&params) {
  state_.source = WorldSource::Fullstate;
  state_.params = params_;
}

void FullstateWorldModel::set_identity(Side side, int unum, bool goalie, std::string_view our_team_name) {
  state_.self.side = side;
  state_.self.unum = unum;
  state_.self.goalie = goalie;
  state_.our_team_name.assign(our_team_name);
}

void FullstateWorldModel::update_fullstate(const protocol::FullstateMessage& fs) {
  const Side our = state_.self.side == Side::Neutral ? Side::Left : state_.self.side;
  const double s = side_sign(our);
  const double rot = our == Side::Right ? 180.0 : 0.0;
  state_.stoppage_steps = (has_data_ && fs.time == last_time_) ? state_.stoppage_steps + 1 : 0;
  last_time_ = fs.time;
  state_.time = fs.time;
  state_.play_mode = fs.play_mode;
  state_.our_score = fs.our_score;
  state_.their_score = fs.their_score;
  if (decision_done_) {  // keep what was heard since the last decision
    state_.heard_count = 0;
    decision_done_ = false;
  }

  state_.ball.pos = {fs.ball_x * s, fs.ball_y * s};
  state_.ball.vel = {fs.ball_vx * s, fs.ball_vy * s};
  state_.ball.pos_count = 0;
  state_.ball.vel_count = 0;

  SelfInfo& self = state_.self;
  self.view_width = fs.view_width;
  self.view_quality = fs.view_quality;
  self.arm_movable = fs.arm_movable;
  self.arm_expires = fs.arm_expires;
  int n = 0;
  for (int i = 0; i < fs.player_count && i < static_cast<int>(fs.players.size()); ++i) {
    const protocol::FullstatePlayer& fp = fs.players[static_cast<std::size_t>(i)];
    const Vec2 pos{fp.x * s, fp.y * s};
    const Vec2 vel{fp.vx * s, fp.vy * s};
    const double body = normalize_deg(fp.body + rot);
    if (fp.side == our && fp.unum == self.unum) {
      self.goalie = fp.goalie;
      self.type_id = fp.type_id;
      self.pos = pos;
      self.vel = vel;
      self.body = body;
      self.neck = fp.neck;
      self.face = normalize_deg(body + fp.neck);
      self.pos_count = self.vel_count = self.body_count = 0;
      self.pos_error = 0;
      self.stamina = fp.stamina;
      self.effort = fp.effort;
      self.recovery = fp.recovery;
      self.stamina_capacity = fp.capacity;
      self.focus_dist = fp.focus_dist;
      self.focus_dir = fp.focus_dir;
      self.card = fp.card;
      continue;
    }
    if (n >= kMaxPlayers) continue;
    PlayerInfo& p = state_.players[static_cast<std::size_t>(n++)];
    p = PlayerInfo{};
    p.side = fp.side;
    p.unum = fp.unum;
    p.goalie = fp.goalie;
    p.type_id = fp.type_id;
    p.pos = pos;
    p.vel = vel;
    p.body = body;
    p.face = normalize_deg(body + fp.neck);
    p.pos_count = p.vel_count = p.body_count = p.face_count = 0;
    p.tackling = fp.tackling;
    p.kicking = fp.kicking;
    p.charged = fp.charged;
    p.card = fp.card;
    p.pointing = fp.pointing;
    if (fp.pointing) {
      p.point_dir = normalize_deg(body + fp.neck + fp.arm_dir_rad * kRad2Deg);
      p.point_count = 0;
    }
    p.stamina = fp.stamina;
    p.stamina_count = 0;
  }
  state_.player_count = n;
  has_data_ = true;
  state_.valid = true;
}

void FullstateWorldModel::update_hear(const protocol::HearMessage& hear) {
  if (decision_done_) {
    state_.heard_count = 0;
    decision_done_ = false;
  }
  // Play mode and score come from the fullstate itself; keep the messages and cards.
  const PlayMode mode = state_.play_mode;
  const int ours = state_.our_score, theirs = state_.their_score;
  apply_hear(state_, cards_, hear, state_.self.side == Side::Neutral ? Side::Left : state_.self.side);
  if (has_data_) {
    state_.our_score = ours;
    state_.their_score = theirs;
    if (!hear.has_play_mode) state_.play_mode = mode;
  }
}

void FullstateWorldModel::prepare_decision() {
  fill_derived(state_, *params_);
  decision_done_ = true;
}

}  // namespace fullback::world
