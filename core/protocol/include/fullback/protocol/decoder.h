#pragma once
// Decodes one server datagram at a time into reusable message structs. A Decoder owns all its
// output storage, so decoding allocates nothing once constructed. Malformed or unknown input
// is counted and described, never fatal and never thrown.
#include <array>
#include <cstdint>
#include <string_view>

#include <fullback/protocol/messages.h>
#include <fullback/sdk/params.h>

namespace fullback::protocol {

class SexpTokenizer;
namespace detail { struct ParseError; }

struct DecodeStats {
  std::array<std::uint64_t, static_cast<std::size_t>(MessageType::Count_)> by_type{};
  std::uint64_t malformed = 0;   ///< not a well-formed S-expression, or a known message with bad fields
  std::uint64_t unknown = 0;     ///< well-formed but of a type we do not know
  std::uint64_t param_errors = 0;///< server_param / player_param / player_type entries not understood
};

class Decoder {
 public:
  Decoder();

  /// Decodes `datagram` (trailing NUL optional). Returns its type; the matching accessor
  /// below then holds the content until the next call. Views point into `datagram`.
  /// Returns MessageType::Malformed (with last_error()) for bad input.
  MessageType decode(std::string_view datagram);

  const InitReply& init() const { return init_; }
  const Reply& reply() const { return reply_; }              ///< Error, Warning, Ok
  const SeeMessage& see() const { return see_; }
  const SenseBodyMessage& sense_body() const { return sense_body_; }
  const HearMessage& hear() const { return hear_; }
  const FullstateMessage& fullstate() const { return fullstate_; }
  const ChangePlayerTypeMessage& change_player_type() const { return change_player_type_; }
  const ScoreMessage& score() const { return score_; }
  const SeeGlobalMessage& see_global() const { return see_global_; }
  /// Last decoded (server_param ...), (player_param ...) and (player_type ...), applied onto
  /// the values held here (spec defaults until received).
  const ServerParams& server_params() const { return server_params_; }
  const PlayerParams& player_params() const { return player_params_; }
  const PlayerType& player_type() const { return player_type_; }
  /// Every (player_type ...) received so far, by id (defaults until received).
  const std::array<PlayerType, kMaxPlayerTypes>& player_types() const { return player_types_; }

  /// Why the last decode returned Malformed (or Unknown), e.g. "see: bad number 'x1' at byte 42".
  std::string_view last_error() const { return {error_.data(), error_size_}; }
  const DecodeStats& stats() const { return stats_; }

 private:
  MessageType decode_body(std::string_view datagram);
  /// Parses the body of the message called `name` into its struct; Unknown for a name it does
  /// not know. `ok` is false when the body is malformed (`e` says why).
  MessageType parse_body(std::string_view name, SexpTokenizer& c, detail::ParseError& e, bool& ok);
  /// Writes "<message>: <what> '<token>' at byte <offset>" into error_.
  void set_error(std::string_view message, std::string_view what, std::string_view token, std::size_t offset);

  InitReply init_;
  Reply reply_;
  SeeMessage see_;
  SenseBodyMessage sense_body_;
  HearMessage hear_;
  FullstateMessage fullstate_;
  ChangePlayerTypeMessage change_player_type_;
  ScoreMessage score_;
  SeeGlobalMessage see_global_;
  ServerParams server_params_;
  PlayerParams player_params_;
  PlayerType player_type_;
  std::array<PlayerType, kMaxPlayerTypes> player_types_{};
  std::array<char, 160> error_{};
  std::size_t error_size_ = 0;
  DecodeStats stats_;
  PlayMode last_play_mode_ = PlayMode::BeforeKickOff;  ///< speeds up the fullstate pmode lookup
};

}  // namespace fullback::protocol
