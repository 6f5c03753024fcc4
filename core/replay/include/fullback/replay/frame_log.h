#pragma once
// A game log reduced to what the replay draws, read with the streaming .rcg reader
// (fullback::match::RcgParser): one row of quantised integers per show line, plus the play
// mode and team/score events by the frame they start at.
//
// Row layout (kColumns integers): time, ball x, ball y, then for each of the 22 slots (left
// 1..11, right 1..11): state (-1 when absent), type, x, y, body, neck, view width, stamina.
// Positions are centimetres, angles tenths of a degree (body global, neck relative to body),
// view width whole degrees (negative: low quality), stamina whole units (-1 unknown).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <fullback/match/rcg_reader.h>

namespace fullback::replay {

struct FrameLog {
  static constexpr int kSlots = match::RcgShow::kSlots;
  static constexpr int kSlotFields = 8;
  enum SlotField { State, Type, X, Y, Body, Neck, View, Stamina };
  static constexpr int kHeadColumns = 3;  ///< time, ball x, ball y
  static constexpr int kColumns = kHeadColumns + kSlots * kSlotFields;
  static constexpr int column(int slot, SlotField f) { return kHeadColumns + slot * kSlotFields + f; }

  struct ModeEvent {
    int frame = 0;  ///< first frame it applies to
    int time = 0;
    std::string mode;
  };
  struct TeamEvent {
    int frame = 0;
    int time = 0;
    std::string left, right;
    int score_l = 0, score_r = 0;
  };

  int frames = 0;
  std::vector<std::int32_t> values;  ///< frames x kColumns, row-major
  std::vector<ModeEvent> modes;
  std::vector<TeamEvent> teams;
  std::map<int, match::RcgPlayerType> types;
  match::RcgParams params;

  // How the reading went.
  bool ok = false;           ///< a ULG5/6 log with at least one show
  std::string error;         ///< why not, naming the file
  match::RcgReadStats stats;
  bool cut_off = false;      ///< the file ends without a newline: the writer stopped mid-line

  std::int32_t at(int frame, int col) const {
    return values[static_cast<std::size_t>(frame) * kColumns + static_cast<std::size_t>(col)];
  }
  int time(int frame) const { return at(frame, 0); }
  int last_time() const { return frames > 0 ? time(frames - 1) : 0; }
};

/// Reads a .rcg file. A log whose end is missing or that has unreadable lines is still ok when
/// some shows were read (cut_off / stats.skipped tell where it stopped).
FrameLog load_frame_log(const std::string& path);
/// The same over text in memory (tests).
FrameLog load_frame_log_text(std::string_view text);

/// The row of one show (what load_frame_log stores), for tests and tools.
void quantise_show(const match::RcgShow& show, std::int32_t* row);

}  // namespace fullback::replay
