#pragma once
// A recorded client transcript ("recv <msg>" / "send <msg>" lines, fixtures format) decoded
// into per-cycle world-model inputs: each cycle starts at a sense_body and carries the
// commands sent since the previous one, the see/fullstate/hear messages that followed it,
// and the player-type changes. Decoded once at load, so replays and benchmarks only run the
// world models.
#include <memory>
#include <string>
#include <vector>

#include <fullback/protocol/messages.h>
#include <fullback/sdk/commands.h>
#include <fullback/sdk/world_state.h>

namespace fullback::wm_accuracy {

struct CycleInput {
  protocol::SenseBodyMessage sense_body;
  CommandSet last_sent;                 ///< commands sent since the previous sense_body
  bool has_see = false;
  protocol::SeeMessage see;
  bool has_fullstate = false;
  protocol::FullstateMessage fullstate;
  std::vector<protocol::HearMessage> hears;
  std::vector<protocol::ChangePlayerTypeMessage> type_changes;  ///< apply before sense_body
};

struct Transcript {
  std::string text;                     ///< the whole file; message views point into it
  GameParams params;                    ///< from server_param / player_param / player_type
  Side side = Side::Neutral;
  int unum = 0;
  bool goalie = false;
  std::string team_name;
  std::vector<CycleInput> cycles;
  int decode_errors = 0;
};

/// Loads and decodes a transcript. Returns nullptr and sets `error` (naming the file and
/// line) when the file cannot be read or has no (init ...) reply.
std::unique_ptr<Transcript> load_transcript(const std::string& path, std::string& error);

}  // namespace fullback::wm_accuracy
