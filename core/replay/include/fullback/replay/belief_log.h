#pragma once
// Reads the belief logs players write with --belief-log (core/world/belief_recorder.h; the
// format is in docs/replay.md) into integer columns for the replay page.
//
// One observer = one file. Row layout (kColumns integers a record): time, self x, self y (cm),
// body, neck (tenths of a degree), view width (degrees), self count, ball x, ball y (cm), ball
// count, receiver, then for each of the 22 slots (left 1..11, right 1..11) x, y (decimetres) and
// count (-1: not in the world model). Players the WM has not identified are kept apart as a list
// per record: side (0 l, 1 r, 2 unknown), x, y (decimetres), count.
#include <cstdint>
#include <string>
#include <vector>

namespace fullback::replay {

struct ObserverBeliefs {
  static constexpr int kSlots = 22;
  static constexpr int kHeadColumns = 11;
  enum Head { Time, SelfX, SelfY, Body, Neck, View, SelfCount, BallX, BallY, BallCount, Receiver };
  static constexpr int kColumns = kHeadColumns + kSlots * 3;
  static constexpr int slot_column(int slot) { return kHeadColumns + 3 * slot; }  ///< x; y and count follow

  struct Anonymous {
    std::int32_t side = 2, x = 0, y = 0, count = 0;
  };

  char side = 'l';
  int unum = 0;
  std::string team;
  std::string file;
  int records = 0;
  std::vector<std::int32_t> values;           ///< records x kColumns, row-major
  std::vector<std::int32_t> anonymous_count;  ///< per record
  std::vector<Anonymous> anonymous;           ///< all records' lists, in order
  int skipped_lines = 0;                      ///< malformed (or cut-off) lines

  std::string id() const {
    std::string s(1, side);
    s += std::to_string(unum);
    return s;
  }
  int slot() const { return (side == 'r' ? 11 : 0) + unum - 1; }
};

struct BeliefSet {
  std::vector<ObserverBeliefs> observers;  ///< sorted by slot
  std::vector<std::string> warnings;       ///< files that could not be read, naming them
};

/// Reads one belief file. False (with `error` naming the file) when it has no valid header.
bool load_belief_file(const std::string& path, ObserverBeliefs& out, std::string& error);
/// Reads every *.belief file of a directory. An unreadable file is a warning, not fatal.
BeliefSet load_belief_dir(const std::string& dir);

/// The encoded observer: its columns, then per record the anonymous list (count, then side, x,
/// y, count each), as zigzag varints.
std::vector<std::uint8_t> encode_observer(const ObserverBeliefs& o);

}  // namespace fullback::replay
