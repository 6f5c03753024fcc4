#pragma once
// The noisy world model (WM): an estimate of the whole game built only from what a player
// senses (see, sense_body, hear), in the own-team frame. Call order per cycle:
//   update_sense_body (starts the cycle, dead-reckons with the commands sent last cycle),
//   then update_see (if a see arrived), update_hear (any number), then prepare_decision.
// Fixed-size state: nothing is allocated per cycle. No globals: one instance per player.
#include <array>
#include <string_view>

#include <fullback/protocol/messages.h>
#include <fullback/protocol/team_message.h>
#include <fullback/sdk/commands.h>
#include <fullback/sdk/world_state.h>
#include <fullback/world/object_filter.h>
#include <fullback/world/player_tracker.h>
#include <fullback/world/referee_tracker.h>
#include <fullback/world/self_localizer.h>

namespace fullback::world {

class WorldModel {
 public:
  explicit WorldModel(const GameParams& params);  ///< params owned by the caller, outlive the WM

  void set_identity(Side side, int unum, bool goalie, std::string_view our_team_name);
  /// Starts a cycle: dead-reckons self, ball and players with the commands sent last cycle.
  void update_sense_body(const protocol::SenseBodyMessage& sb, const CommandSet& last_sent);
  void update_see(const protocol::SeeMessage& see);
  /// Play modes, goals, messages. state().heard holds the messages since the last
  /// prepare_decision (up to kMaxHeard). A teammate's Fullback message
  /// (fullback/protocol/team_message.h) is merged into the ball and players when it is fresher
  /// than what we know.
  void update_hear(const protocol::HearMessage& hear);
  void update_change_player_type(const protocol::ChangePlayerTypeMessage& m);
  /// Derived fields: kickable, ball distance, tackle/catch probabilities, offside line,
  /// player distances.
  void prepare_decision();
  const WorldState& state() const { return state_; }

  /// Diagnostics of the last self localisation (landmarks used, estimated variances).
  const SelfEstimate& last_localization() const { return last_loc_; }
  int last_see_time() const { return last_see_time_; }
  /// Teammates' ball reports merged so far (diagnostics and tests).
  int heard_balls_used() const { return heard_balls_used_; }

 private:
  /// Which of last cycle's commands the server executed (its sense_body counters grew).
  struct ExecutedCommands {
    bool kicked = false, dashed = false, turned = false, necked = false, moved = false;
  };
  /// The command counters of the last sense_body.
  struct CommandCounts {
    int kick = 0, dash = 0, turn = 0, turn_neck = 0, move = 0, tackle = 0;
  };
  ExecutedCommands executed_commands(const protocol::SenseBodyMessage& sb, bool first);
  void update_self_angles(const protocol::SenseBodyMessage& sb, const CommandSet& last_sent,
                          const ExecutedCommands& ran, bool first);
  void update_self_motion(const protocol::SenseBodyMessage& sb, const CommandSet& last_sent,
                          const ExecutedCommands& ran);
  void predict_ball_and_players(const protocol::SenseBodyMessage& sb, const CommandSet& last_sent, bool kicked);
  void update_stamina(const protocol::SenseBodyMessage& sb, bool first);
  void copy_body_sensor(const protocol::SenseBodyMessage& sb);
  void localize_from_see(const protocol::SeeMessage& see);
  PolarSighting polar_sighting(double face, double dist, double dir, bool has_change, double dist_change,
                               double dir_change, double& dist_halfwidth) const;
  void update_ball_from_see(const protocol::SeeMessage& see, double face);
  void update_players_from_see(const protocol::SeeMessage& see, double face);
  void predict_ball(const protocol::SenseBodyMessage& sb, bool kicked, const CommandSet& last_sent);
  void export_state();
  void apply_kick_off_placement();
  void consume_heard();
  void merge_team_message(int speaker, const protocol::TeamMessage& m);
  void merge_heard_ball(const protocol::HeardBall& b);
  PlayerMotion player_motion() const;
  double self_decay() const;

  const GameParams* params_;
  WorldState state_;
  int sign_ = 1;                 // +1 left, -1 right
  bool have_sense_body_ = false;
  int last_sb_time_ = -1;
  double prev_capacity_ = 0;
  bool decision_done_ = false;   // the heard list was handed to a decision

  // Self estimate (own-team frame).
  Vec2 pos_;
  double pos_var_ = 1e6;
  bool have_pos_ = false;
  double body_ = 0;
  double neck_ = 0;
  double face_var_ = 1e6;
  bool have_face_ = false;
  double speed_ = 0;             // last sense_body speed and direction (relative to head)
  double speed_dir_ = 0;
  Vec2 vel_;
  Vec2 pos_before_step_;         // where our last kick was made from
  int pos_count_ = kNeverSeen;
  int body_count_ = kNeverSeen;
  CommandCounts counts_;
  SelfEstimate last_loc_;
  int last_see_time_ = -1;

  // Ball.
  ObjectFilter ball_;
  int ball_pos_count_ = kNeverSeen;
  int ball_vel_count_ = kNeverSeen;
  bool holding_ball_ = false;    // our goalie caught it
  bool kicked_last_step_ = false; // our kick acted in the last step: teammates' reports predate it
  int heard_balls_used_ = 0;

  // Other players.
  PlayerTracker players_;
  std::array<PlayerSighting, 32> sightings_{};
  std::array<int, 12> our_types_{};
  std::array<int, 12> their_types_{};
  CardBook cards_;
};

}  // namespace fullback::world
