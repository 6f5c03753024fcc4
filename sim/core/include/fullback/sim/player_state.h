#pragma once
// One player as the simulator stores it: plain values, global frame, angles in degrees.
#include <cstdint>

#include <fullback/sdk/geom/vector2.h>
#include <fullback/sdk/types.h>

namespace fullback::sim {

/// sense_body / fullstate counters (docs/protocol.md §7.4).
struct CommandCounters {
  int kick = 0, dash = 0, turn = 0, catch_ = 0, move = 0, turn_neck = 0;
  int change_view = 0, say = 0, change_focus = 0, tackle = 0, point_to = 0;
};

/// A dash received this cycle, one entry per leg; executed at the start of the next step.
struct PendingLeg {
  bool used = false;        ///< the leg already got a dash (or a turn/move/tackle) this cycle
  bool dash = false;        ///< a dash is queued for this leg
  double power = 0;         ///< already clipped to [min_dash_power, max_dash_power]
  double dir = 0;           ///< degrees, clipped and rounded to dash_angle_step
};

struct Player {
  Side side = Side::Neutral;
  int unum = 0;
  bool enabled = false;     ///< connected and not sent off
  bool goalie = false;
  int type = 0;             ///< heterogeneous type id
  bool substituted = false; ///< type set explicitly (keeps it at the first kick-off)

  Vec2 pos;
  Vec2 vel;
  Vec2 accel;
  double body = 0;          ///< committed global body direction
  double neck = 0;          ///< committed neck angle relative to the body
  double body_next = 0;     ///< turn target, committed at the next step
  double neck_next = 0;

  double stamina = 8000;
  double effort = 1;
  double recovery = 1;
  double capacity = 130600;

  ViewWidth view_width = ViewWidth::Normal;
  ViewQuality view_quality = ViewQuality::High;
  bool synch_see = true;    ///< synchronous vision (automatic for protocol >= 18); the server sets it
  /// Visible angle in degrees: 60/120/180 with synch see, 45/90/180 otherwise.
  double visible_angle(double visible_angle_param = 90.0) const {
    if (synch_see) return visible_angle_deg(view_width, visible_angle_param);
    return view_width == ViewWidth::Narrow ? visible_angle_param / 2 : view_width == ViewWidth::Normal ? visible_angle_param : visible_angle_param * 2;
  }
  double focus_dist = 0;    ///< v18 focus point, relative to the head
  double focus_dir = 0;

  int arm_timer = 20;       ///< steps since the last pointto; points while < point_to_duration
  Vec2 arm_target;          ///< global point
  bool arm_pointing(int point_to_duration) const { return arm_timer < point_to_duration; }

  CommandCounters counts;
  PendingLeg leg_l, leg_r;
  bool body_done = false;   ///< a body command was accepted this cycle (§5.4)
  bool neck_done = false;   ///< a turn_neck was accepted this cycle

  int kick_cycles = 0;      ///< 1 at a kick, -1 per step down to -1; >= 0: the `k` flag (kicked())
  int dash_cycles = 0;      ///< 1 at a dash, -1 per step down to -1; >= 0: dashed this or last cycle
  int tackle_cycles = 0;    ///< > 0: frozen after a tackle, `t` flag
  int foul_cycles = 0;      ///< > 0: frozen after being foul-charged, `f` flag
  int catch_ban = 0;        ///< goalie: steps until the next catch is allowed
  int goalie_moves = 0;     ///< moves done since the last catch
  bool kick_fault = false;  ///< the kick of this cycle missed (sensor state)
  bool tackle_fault = false;

  Card card = Card::None;
  int yellow_cards = 0;

  int hear_capacity_our = 1;   ///< hearing capacity for teammates' messages (§11)
  int hear_capacity_opp = 1;

  // Collisions shown in the sense_body after the last step (`(collision ...)`): those of the
  // step plus those caused between the steps before it (catch, trainer moves, set-play clearing).
  bool collided_ball = false;
  bool collided_player = false;
  bool collided_post = false;
  std::uint8_t pending_collisions = 0;  ///< bit 0 ball, bit 1 player: caused since the last step

  bool kicked() const { return kick_cycles >= 0; }
  bool dashed() const { return dash_cycles >= 0; }
  bool tackling() const { return tackle_cycles > 0; }
  bool foul_charged() const { return foul_cycles > 0; }
  bool frozen() const { return tackle_cycles > 0 || foul_cycles > 0; }
};

}  // namespace fullback::sim
