#pragma once
// Turns a world view into the feature block of layout.h (raw values, NaN where missing, masks
// 1/0), from the ball holder's point of view (the view's self). The dataset writer and any
// predictor plugin call this same function, so training and play see identical features.
// Allocates nothing; every value's definition is in docs/dataset.md.
#include <span>

#include <fullback/sdk/export.h>
#include <fullback/sdk/features/layout.h>
#include <fullback/sdk/kick_decision.h>
#include <fullback/sdk/world_view.h>

namespace fullback::features {

struct ExtractInfo {
  int unplaced = 0;  ///< players seen but not put in a slot (team unknown, or a 12th of a team)
};

/// Writes kFeatureCount values into `out` (which must hold at least that many).
FULLBACK_SDK_API ExtractInfo extract_features(const WorldView& w, std::span<float> out);

/// Writes the kLabelCount label columns (schema.h LabelColumn order) of a kick decision made
/// by `holder_unum`. The target unum of hold, dribble and shoot is the holder's.
FULLBACK_SDK_API void extract_labels(const KickDecision& d, int holder_unum, std::span<float> out);

}  // namespace fullback::features
