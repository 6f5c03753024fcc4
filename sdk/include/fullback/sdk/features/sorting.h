#pragma once
// The ten player orderings of the paper's Table 4, applied to each team separately. Rows are
// stored in the canonical slot layout (layout.h); a sorting permutes whole slot blocks when the
// data is read or a predictor builds its input. Python's fullback_data sorts the same way (same
// keys computed in double from the stored float32 values, same tie rule).
//
// Keys (ascending, ties by canonical slot; empty slots always last, in canonical order):
//   x     descending x
//   unum  shirt number (unknown numbers after the known ones)
//   afc   direction from the player to the centre of the field, degrees in [0, 360)
//   ak    direction from the player to the ball holder, [0, 360); the holder's own is 0
//   akg   direction from the player to the centre of the goal his team attacks, [0, 360)
//   *_fk  the same, with the holder first (the opponents' order is the plain one)
#include <optional>
#include <span>
#include <string_view>

#include <fullback/sdk/export.h>
#include <fullback/sdk/features/layout.h>

namespace fullback::features {

enum class Sorting : unsigned char { X, XFk, Unum, UnumFk, Afc, AfcFk, Ak, AkFk, Akg, AkgFk };
inline constexpr int kSortingCount = 10;

/// "x", "x_fk", "unum", "unum_fk", "afc", "afc_fk", "ak", "ak_fk", "akg", "akg_fk".
FULLBACK_SDK_API std::string_view sorting_name(Sorting s);
FULLBACK_SDK_API std::optional<Sorting> parse_sorting(std::string_view name);

/// The order of one team's slots in a feature block (kFeatureCount values): order[i] is the
/// canonical slot placed at position i.
FULLBACK_SDK_API void sort_team(std::span<const float> features, Team team, Sorting s, std::span<int, kSlotsPerTeam> order);

/// Copies `features` into `out` (both kFeatureCount) with both teams' slot blocks in sorted
/// order; the global block is unchanged. Allocates nothing.
FULLBACK_SDK_API void apply_sorting(std::span<const float> features, Sorting s, std::span<float> out);

/// TargetIndex: the 0-based position, after sorting, of the teammate slot holding
/// `target_unum`; -1 when no slot holds that number (or target_unum is 0).
FULLBACK_SDK_API int target_index(std::span<const float> features, Sorting s, int target_unum);

}  // namespace fullback::features
