#pragma once
// What a behaviour writes its commands into. It wraps the cycle's CommandSet: the first body
// command of a cycle wins (later ones return false and change nothing); neck, view, say, point
// and attention commands are last-writer-wins. Helpers turn targets into raw commands.
#include <string_view>

#include <fullback/sdk/commands.h>
#include <fullback/sdk/export.h>
#include <fullback/sdk/geom/vector2.h>
#include <fullback/sdk/world_view.h>

namespace fullback {

class FULLBACK_SDK_API Actions {
 public:
  Actions(CommandSet& out, const WorldView& world) : out_(&out), world_(&world) {}

  const CommandSet& commands() const { return *out_; }
  const WorldView& world() const { return *world_; }
  bool has_body() const { return out_->has_body(); }

  // ---- raw body commands (return false when a body command was already set) ----
  bool dash(double power, double dir = 0.0);
  bool turn(double moment);
  bool kick(double power, double dir);
  bool tackle(double dir, bool foul = false);
  bool catch_ball(double dir);
  bool move(Vec2 pos);

  // ---- other commands ----
  void turn_neck(double moment);
  void change_view(ViewWidth width);
  void say(std::string_view message);
  void point_to(double dist, double dir);
  void attention_to(int teammate_unum);

  // ---- helpers on the world view (own-team frame) ----
  /// Turns the body towards a point (one turn, limited by inertia). False if a body command was set.
  bool turn_to(Vec2 target);
  /// Turns when the target is more than `angle_tolerance` degrees off, dashes otherwise;
  /// does nothing (returns false) inside `dist_tolerance`.
  bool go_to(Vec2 target, double dist_tolerance = 0.5, double power = 100.0, double angle_tolerance = 15.0);
  /// Kicks so the ball leaves with velocity `vel` (as closely as max power allows).
  bool kick_to_velocity(Vec2 vel);
  /// Kicks towards `target` so the ball starts at `first_speed`.
  bool kick_to(Vec2 target, double first_speed);
  /// Turns the neck so the face points at a global direction (clamped to the neck range).
  void look_at_dir(double global_dir);

 private:
  CommandSet* out_;
  const WorldView* world_;
};

struct KickDecision;
struct ViewDecision;
/// What the host does with a kick decision after the kick slot ran: when no body command was
/// written and the decision has a first kick speed > 0, kick with that velocity.
FULLBACK_SDK_API void apply_kick_decision(const KickDecision& d, Actions& act);
/// Writes a view decision: change_view when the width differs, turn_neck towards the face
/// direction, accounting for a turn already in the body command.
FULLBACK_SDK_API void apply_view_decision(const ViewDecision& d, Actions& act);

}  // namespace fullback
