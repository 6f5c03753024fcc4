#pragma once
// Which heterogeneous type a role gets. Players choose one after the other in a priority order;
// each takes the best type still available for what its role wants:
//   Speed   - the fastest real top speed; speeds within speed_tolerance count as equal and
//             then fewer cycles to top speed, then less stamina per metre decide (forwards, wings);
//   Stamina - the best weighted sum of stamina economy (stamina per metre at top speed), kick
//             reach (kickable area) and top speed, each normalised over the candidate types;
//   Default - type 0 (the goalie); when type 0 is not available, as Stamina.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <fullback/coach/type_profile.h>
#include <fullback/sdk/params.h>

namespace fullback::coach {

enum class TypeWant : std::uint8_t { Speed, Stamina, Default };
const char* want_name(TypeWant w);

struct ChoiceSettings {
  std::array<TypeWant, 12> want{};   ///< by shirt number 1..11 (index 0 unused)
  std::vector<int> order;            ///< every shirt number 1..11 once, the first chooses first
  double speed_tolerance = 0.01;
  double stamina_weight = 1.0, kick_weight = 0.5, speed_weight = 0.5;
};

/// How many more players may take each type (0 = not available).
struct TypeBudget {
  std::array<int, kMaxPlayerTypes> left{};
  int type_count = 0;
  bool available(int type) const { return type >= 0 && type < type_count && left[static_cast<std::size_t>(type)] > 0; }
};

/// The Stamina want's score of one type (higher is better): the weighted sum of its stamina
/// economy, kickable area and top speed, each mapped onto [0, 1] over `all`.
double stamina_score(const TypeProfile& type, std::span<const TypeProfile> all, const ChoiceSettings& s);

/// The best available type for `want`, or -1 when none is available.
int choose_type(TypeWant want, std::span<const TypeProfile> types, const TypeBudget& budget, const ChoiceSettings& s);

/// The whole team's assignment: plan[unum] for 1..11 (-1 = no type left), taking types out of
/// `budget` in s.order.
std::array<int, 12> plan_types(std::span<const TypeProfile> types, TypeBudget budget, const ChoiceSettings& s);

/// The order 11 players choose in: `first` (duplicates and numbers outside 1..11 dropped), then
/// the others by number.
std::vector<int> full_order(std::span<const int> first);

}  // namespace fullback::coach
