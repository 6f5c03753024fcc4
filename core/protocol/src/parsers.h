#pragma once
// Internal: one parser per message body. Each is called with the cursor just after the
// message keyword and must consume the message's closing ')'. On failure it fills ParseError
// and returns false; the caller turns that into MessageType::Malformed.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include <fullback/protocol/messages.h>
#include <fullback/protocol/sexp_tokenizer.h>
#include <fullback/sdk/params.h>

namespace fullback::protocol::detail {

struct ParseError {
  const char* what = nullptr;  ///< static text, e.g. "bad number"
  std::size_t offset = 0;      ///< byte offset where the problem was found
  std::string_view token;      ///< the offending token, possibly empty
};

/// Records an error at the cursor's next token and returns false.
inline bool fail(SexpTokenizer& c, ParseError& e, const char* what) {
  const Token t = c.peek();
  e.what = what;
  e.offset = t.offset;
  e.token = t.text.substr(0, 24);
  return false;
}

bool parse_see(SexpTokenizer& c, SeeMessage& m, ParseError& e);
bool parse_sense_body(SexpTokenizer& c, SenseBodyMessage& m, ParseError& e);
bool parse_fullstate(SexpTokenizer& c, FullstateMessage& m, PlayMode& last_mode, ParseError& e);
bool parse_hear(SexpTokenizer& c, HearMessage& m, ParseError& e);
bool parse_see_global(SexpTokenizer& c, SeeGlobalMessage& m, ParseError& e);

/// (arm (movable c) (expires c) (target D DIR) (count n)) after "arm"; shared by sense_body
/// and fullstate.
bool parse_arm(SexpTokenizer& c, int& movable, int& expires, double& target_dist, double& target_dir,
               int& count, ParseError& e);

/// (name value)... after server_param / player_param; unknown names and bad values are
/// counted in param_errors, not fatal.
bool parse_server_params(SexpTokenizer& c, ServerParams& p, std::uint64_t& param_errors, ParseError& e);
bool parse_player_params(SexpTokenizer& c, PlayerParams& p, std::uint64_t& param_errors, ParseError& e);
bool parse_player_type(SexpTokenizer& c, PlayerType& t, std::uint64_t& param_errors, ParseError& e);

/// Play mode by name, trying `last` first (the same mode repeats every cycle).
std::optional<PlayMode> find_play_mode(std::string_view name, PlayMode& last);
/// "none" / "yellow" / "red".
bool parse_card(std::string_view s, Card& out);

}  // namespace fullback::protocol::detail
