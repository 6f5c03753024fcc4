#pragma once
// The dataset's one schema, defined here and nowhere else: every column of a row (meta, then
// the features of layout.h, then the labels of Table 5) with its name, section, group, slot,
// unit, mask column and normalisation. Values are stored raw; normalisation is part of the
// schema (x' = (x - shift) * scale, then a missing value becomes 0) and is applied the same way
// by training (reading schema.json) and at run time (normalise_features). The hash identifies
// the layout: a dataset, a weights file and a binary agree when their hashes do.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <fullback/sdk/export.h>
#include <fullback/sdk/features/layout.h>

namespace fullback::features {

enum class Section : std::uint8_t { Meta, Feature, Label };
enum class ColumnKind : std::uint8_t { Value, Mask };

struct Column {
  std::string name;         ///< unique: "ball_x", "tm3.x", "op10.m_type", "label.category"
  std::string feature;      ///< the name without the slot prefix: "x", "m_type", "category"
  Section section = Section::Feature;
  std::string group;        ///< "meta", "ball", "dribble", "other", "player", "mask", "label"
  int team = -1;            ///< 0 ours, 1 theirs, -1 not a player column
  int slot = -1;            ///< 0..10 within the team, -1 not a player column
  std::string unit;         ///< "m", "deg", "m/cycle", "cycles", "bool", "code", "count", ...
  ColumnKind kind = ColumnKind::Value;
  int mask = -1;            ///< row index of the mask column saying whether this value is known; -1: always known
  double shift = 0;         ///< normalisation: x' = (x - shift) * scale
  double scale = 1;
  std::string description;
};

/// Meta columns, first in every row.
enum MetaColumn : int { kMetaMatch, kMetaSide, kMetaUnum, kMetaCycle, kMetaPlayMode, kMetaKickWorld, kMetaOurScore,
                        kMetaTheirScore, kMetaUnplaced, kMetaCount };
/// Label columns, last in every row.
enum LabelColumn : int { kLabelCategory, kLabelTargetUnum, kLabelDescription, kLabelTargetX, kLabelTargetY,
                         kLabelFirstKickAngle, kLabelFirstKickSpeed, kLabelCount };

inline constexpr int kRowMetaBegin = 0;
inline constexpr int kRowFeatureBegin = kMetaCount;
inline constexpr int kRowLabelBegin = kRowFeatureBegin + kFeatureCount;
inline constexpr int kRowWidth = kRowLabelBegin + kLabelCount;

class FULLBACK_SDK_API Schema {
 public:
  Schema();  ///< builds the one layout
  const std::vector<Column>& columns() const { return columns_; }
  int width() const { return static_cast<int>(columns_.size()); }
  /// Row index of a column by name, -1 when there is none.
  int index(std::string_view name) const;
  /// 64-bit FNV-1a of the layout (names, order, units, masks, normalisation), as 16 hex digits.
  std::uint64_t hash() const { return hash_; }
  std::string hash_hex() const;
  /// schema.json: the whole layout and its conventions (see docs/dataset.md).
  std::string to_json() const;

 private:
  std::vector<Column> columns_;
  std::uint64_t hash_ = 0;
};

/// The schema (built once; immutable).
FULLBACK_SDK_API const Schema& dataset_schema();

/// Normalises a feature block (kFeatureCount values, as extract_features writes them) in
/// place: x' = (x - shift) * scale; missing (NaN) values become 0. Allocates nothing.
FULLBACK_SDK_API void normalise_features(std::span<float> features);

}  // namespace fullback::features
