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

/// What a kick decision chose, logged as its label.
struct FULLBACK_SDK_API KickDecision {
  enum class Category : std::uint8_t { None, Hold, Dribble, Pass, Shoot, Clear };
  Category category = Category::None;
  int target_unum = 0;          ///< pass receiver (0: none)
  std::string description;      ///< "direct pass", "lead pass", "through pass", "cross", "dribble", ...
  Vec2 target;                  ///< where the ball should go (own-team frame)
  double first_kick_dir = 0;    ///< global direction of the first kick, degrees
  double first_kick_speed = 0;  ///< ball speed after the first kick, m/cycle
  /// "pass 7 (through pass) -> (20.0, -5.0) dir 12.0 speed 2.50"
  std::string label() const;
};
FULLBACK_SDK_API std::string_view kick_category_name(KickDecision::Category c);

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

/// Every cycle, after the move or kick slot.
class FULLBACK_SDK_API ViewBehaviour : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::View;
  ~ViewBehaviour() override;
  virtual ViewDecision decide(const WorldView& world, const CommandSet& body_so_far) = 0;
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
