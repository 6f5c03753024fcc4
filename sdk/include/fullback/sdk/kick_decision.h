#pragma once
// What a kick decision chose: a typed label (Table 5 of the Cyrus 2021 paper), written as the
// dataset's label and read by the view slot. Plain values, no allocation. The host's own
// fallback kick is not a decision of the kick plugin: the host says so beside the label
// (PluginDecisionMaker::last_kick_was_fallback), the label itself has no "fallback" value.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <fullback/sdk/export.h>
#include <fullback/sdk/geom/vector2.h>

namespace fullback {

/// What kind of action the first kick starts (stored as the dataset's `category` label).
enum class KickCategory : std::uint8_t { None, Hold, Dribble, Pass, Shoot, Clear };

/// How the action is played (the dataset's `description` label): the pass kinds of the chain,
/// then one value per non-pass category.
enum class KickDescription : std::uint8_t { None, DirectPass, LeadPass, ThroughPass, Cross, Dribble, Hold, Shoot, Clear };

struct FULLBACK_SDK_API KickDecision {
  using Category = KickCategory;
  using Description = KickDescription;
  Category category = Category::None;
  int target_unum = 0;                          ///< pass receiver (0: none)
  Description description = Description::None;
  Vec2 target;                                  ///< where the ball should go (own-team frame)
  double first_kick_dir = 0;                    ///< global direction of the first kick, degrees
  double first_kick_speed = 0;                  ///< ball speed after the first kick, m/cycle
  /// "pass 7 (through pass) -> (20.0, -5.0) dir 12.0 speed 2.50"
  std::string label() const;
};

/// "none", "hold", "dribble", "pass", "shoot", "clear".
FULLBACK_SDK_API std::string_view kick_category_name(KickCategory c);
/// "none", "direct pass", "lead pass", "through pass", "cross", "dribble", "hold", "shoot", "clear".
FULLBACK_SDK_API std::string_view kick_description_name(KickDescription d);
/// The inverse of kick_description_name; nullopt for any other text.
FULLBACK_SDK_API std::optional<KickDescription> parse_kick_description(std::string_view name);
/// The category a description belongs to (passes: Pass).
FULLBACK_SDK_API KickCategory kick_description_category(KickDescription d);

}  // namespace fullback
