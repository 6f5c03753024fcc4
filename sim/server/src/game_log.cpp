#include <fullback/sim/server/game_log.h>

#include <cmath>

#include <fullback/sim/server/param_messages.h>

namespace fullback::sim::server {
namespace {

// Player state bits of the monitor protocol (rcssserver types.h: KICK 0x2, GOALIE 0x8).
constexpr unsigned kStand = 0x1, kKick = 0x2, kGoalie = 0x8, kBallCollide = 0x400,
                   kPlayerCollide = 0x800, kTackle = 0x1000, kPostCollide = 0x10000,
                   kFoulCharged = 0x20000, kYellow = 0x40000, kRed = 0x80000;

double q(double v, double prec) { return std::rint(v / prec) * prec; }

}  // namespace

GameLog::~GameLog() { close(); }

void GameLog::close() {
  if (file_) std::fclose(file_);
  file_ = nullptr;
}

bool GameLog::open(const std::string& path, const GameParams& gp, int seed_used, std::string& error) {
  close();
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) {
    error = "cannot open game log file '" + path + "' for writing";
    return false;
  }
  version_ = gp.server.game_log_version >= 6 ? 6 : 5;
  std::fputs(version_ == 6 ? "ULG6\n" : "ULG5\n", file_);
  buf_.clear();
  write_server_param(buf_, gp.server, 19);
  put_line(buf_);
  buf_.clear();
  write_player_param(buf_, gp.player, seed_used);
  put_line(buf_);
  for (int i = 0; i < gp.player.player_types; ++i) {
    buf_.clear();
    PlayerType t = gp.type(i);
    t.id = i;
    write_player_type(buf_, t, 19);
    put_line(buf_);
  }
  return true;
}

void GameLog::put_line(const TextBuffer& b) {
  std::fwrite(b.data(), 1, b.size(), file_);
  std::fputc('\n', file_);
}

void GameLog::write_msg(int time, int board, std::string_view text) {
  if (!file_) return;
  buf_.clear();
  buf_.put("(msg ").put_int(time).put(' ').put_int(board).put(" \"").put(text).put("\")");
  put_line(buf_);
}

void GameLog::format_show(TextBuffer& out, const MatchState& st, const GameParams& gp, const LogPlayerExtras* extras,
                          int version) {
  constexpr double kPrec = 0.0001, kDirPrec = 0.001;
  out.put("(show ").put_int(st.time).put(" ((b) ");
  out.put_num(q(st.ball.pos.x, kPrec)).put(' ').put_num(q(st.ball.pos.y, kPrec)).put(' ');
  out.put_num(q(st.ball.vel.x, kPrec)).put(' ').put_num(q(st.ball.vel.y, kPrec)).put(')');
  for (int i = 0; i < kPlayerSlots; ++i) {
    const Player& p = st.players[i];
    const Side side = i < kTeamSize ? Side::Left : Side::Right;
    const int unum = (i % kTeamSize) + 1;
    unsigned state = 0;
    if (p.enabled) {
      state = kStand;
      if (p.goalie) state |= kGoalie;
      if (p.kick_cycles > 0) state |= kKick;
      if (p.collided_ball) state |= kBallCollide;
      if (p.collided_player) state |= kPlayerCollide;
      if (p.collided_post) state |= kPostCollide;
      if (p.tackling()) state |= kTackle;
      if (p.foul_cycles > 0) state |= kFoulCharged;
      if (p.card == Card::Yellow) state |= kYellow;
      if (p.card == Card::Red) state |= kRed;
    }
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%x", state);
    out.put(" ((").put(side_char(side)).put(' ').put_int(unum).put(") ").put_int(p.type).put(' ');
    out.put(state == 0 ? std::string_view("0") : std::string_view(hex));
    const Vec2 pos = p.enabled ? p.pos : Vec2{-3.0 * unum * side_sign(side), -37.0};
    out.put(' ').put_num(q(pos.x, kPrec)).put(' ').put_num(q(pos.y, kPrec));
    out.put(' ').put_num(q(p.vel.x, kPrec)).put(' ').put_num(q(p.vel.y, kPrec));
    out.put(' ').put_num(q(p.body, kDirPrec)).put(' ').put_num(q(p.neck, kDirPrec));
    if (p.enabled && p.arm_pointing(gp.server.point_to_duration))  // the global point aimed at
      out.put(' ').put_num(q(p.arm_target.x, kPrec)).put(' ').put_num(q(p.arm_target.y, kPrec));
    out.put(" (v ").put(p.view_quality == ViewQuality::Low ? "l " : "h ");
    out.put_num(visible_angle_deg(p.view_width, gp.server.visible_angle)).put(')');
    if (version >= 6) out.put(" (fp ").put_num(q(p.focus_dist, kPrec)).put(' ').put_num(q(p.focus_dir, kPrec)).put(')');
    out.put(" (s ").put_num(p.stamina).put(' ').put_num(p.effort).put(' ').put_num(p.recovery).put(' ');
    out.put_num(p.capacity).put(')');
    const LogPlayerExtras* ex = extras ? &extras[i] : nullptr;
    if (p.enabled && ex && ex->attention_side != Side::Neutral)
      out.put(" (f ").put(side_char(ex->attention_side)).put(' ').put_int(ex->attention_unum).put(')');
    const auto& c = p.counts;
    out.put(" (c ").put_int(c.kick).put(' ').put_int(c.dash).put(' ').put_int(c.turn).put(' ');
    out.put_int(c.catch_).put(' ').put_int(c.move).put(' ').put_int(c.turn_neck).put(' ');
    out.put_int(c.change_view).put(' ').put_int(c.say).put(' ').put_int(c.tackle).put(' ');
    out.put_int(c.point_to).put(' ').put_int(ex ? ex->attention_count : 0);
    if (version >= 6) out.put(' ').put_int(c.change_focus);
    out.put("))");
  }
  out.put(')');
}

void GameLog::write_step(const MatchState& st, const GameParams& gp, std::string_view left, std::string_view right,
                         const LogPlayerExtras* extras) {
  if (!file_) return;
  const int mode = static_cast<int>(st.play_mode);
  if (mode != last_mode_) {
    last_mode_ = mode;
    buf_.clear();
    buf_.put("(playmode ").put_int(st.time).put(' ').put(play_mode_name(st.play_mode)).put(')');
    put_line(buf_);
  }
  if (st.score[0] != last_score_l_ || st.score[1] != last_score_r_ || left != last_left_ || right != last_right_) {
    last_score_l_ = st.score[0];
    last_score_r_ = st.score[1];
    last_left_.assign(left);
    last_right_.assign(right);
    buf_.clear();
    buf_.put("(team ").put_int(st.time).put(' ').put(left.empty() ? "null" : left).put(' ');
    buf_.put(right.empty() ? "null" : right).put(' ').put_int(st.score[0]).put(' ').put_int(st.score[1]).put(')');
    put_line(buf_);
  }
  buf_.clear();
  format_show(buf_, st, gp, extras, version_);
  put_line(buf_);
}

}  // namespace fullback::sim::server
