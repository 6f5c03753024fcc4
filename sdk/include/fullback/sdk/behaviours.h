#pragma once
// The four behaviour interfaces a plugin implements. One object lives per player and slot;
// decide() is called once per cycle on the world the slot is configured for. A behaviour must
// not keep references to the view past the call.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include <fullback/sdk/actions.h>
#include <fullback/sdk/export.h>
#include <fullback/sdk/kick_decision.h>
#include <fullback/sdk/plugin_base.h>
#include <fullback/sdk/predictor.h>
#include <fullback/sdk/world_view.h>

namespace fullback {

/// Ball not kickable: positioning, interception, marking.
class FULLBACK_SDK_API MoveBehaviour : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::Move;
  ~MoveBehaviour() override;
  virtual void decide(const WorldView& world, Actions& act) = 0;
};

/// Ball kickable. Writes its kick (or hold/dribble) into `act` and returns what it chose. When it
/// writes no body command but returns a first kick speed > 0, the host kicks with that velocity.
class FULLBACK_SDK_API KickBehaviour : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::Kick;
  ~KickBehaviour() override;
  virtual KickDecision decide(const WorldView& world, Actions& act) = 0;
};

/// What to see this cycle: the view width and where the face should point.
struct FULLBACK_SDK_API ViewDecision {
  ViewWidth width = ViewWidth::Normal;
  bool turn_neck = false;   ///< false: leave the neck as it is
  double face_dir = 0;      ///< global face direction wanted after this cycle's body turn, degrees
};

/// Every cycle, after the move or kick slot. `body_so_far` is this cycle's commands; `kick` is what
/// the kick slot decided this cycle (its fallback's decision if the plugin failed), nullptr when
/// the ball was not kickable and the move slot played, so a view never re-derives the pass.
class FULLBACK_SDK_API ViewBehaviour : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::View;
  ~ViewBehaviour() override;
  virtual ViewDecision decide(const WorldView& world, const CommandSet& body_so_far, const KickDecision* kick) = 0;
};

/// What a plugin knows of where it runs, and how it reaches the player's predictors.
class FULLBACK_SDK_API PluginContext {
 public:
  virtual ~PluginContext();
  virtual std::string_view role() const = 0;
  virtual int unum() const = 0;
  /// The predictor configured under that name for this player, or nullptr.
  virtual const Predictor* predictor(std::string_view name) const = 0;
  /// predictor(name), or a ParamError naming the role when it has none (call it when loading).
  const Predictor& require_predictor(std::string_view name) const;
  /// This cycle's world of that source while the host runs a decision; nullptr otherwise (or
  /// without fullstate). How a behaviour gives a predictor the world it reads (world_for()).
  virtual const WorldState* world(WorldSource source) const;
};

}  // namespace fullback
