// Decoder: reads the message keyword and hands the body to its parser. The small messages
// (init, reconnect, replies, change_player_type, score, think) are parsed here.
#include <fullback/protocol/decoder.h>

#include <algorithm>

#include "parsers.h"

namespace fullback::protocol {

using detail::fail;
using detail::ParseError;

namespace {

bool parse_side(std::string_view s, Side& out) {
  if (is(s, "l")) out = Side::Left;
  else if (is(s, "r")) out = Side::Right;
  else return false;
  return true;
}

/// (init l 1 MODE) | (init l ok) | (init ok)
bool parse_init(SexpTokenizer& c, InitReply& m, PlayMode& last_mode, ParseError& e) {
  m = InitReply{};
  if (c.keyword("ok")) {
    m.ok_form = true;
    return c.close() || fail(c, e, "expected ')'");
  }
  std::string_view side;
  if (!c.atom(side) || !parse_side(side, m.side)) return fail(c, e, "bad side");
  if (c.keyword("ok")) {
    m.ok_form = true;
    return c.close() || fail(c, e, "expected ')'");
  }
  if (!c.integer(m.unum) || m.unum < 0) return fail(c, e, "bad uniform number");
  std::string_view mode;
  if (!c.atom(mode)) return fail(c, e, "bad play mode");
  const std::optional<PlayMode> pm = detail::find_play_mode(mode, last_mode);
  if (!pm) return fail(c, e, "unknown play mode");
  m.play_mode = *pm;
  return c.close() || fail(c, e, "expected ')'");
}

/// (reconnect l MODE)
bool parse_reconnect(SexpTokenizer& c, InitReply& m, PlayMode& last_mode, ParseError& e) {
  m = InitReply{};
  std::string_view side, mode;
  if (!c.atom(side) || !parse_side(side, m.side)) return fail(c, e, "bad side");
  if (!c.atom(mode)) return fail(c, e, "bad play mode");
  const std::optional<PlayMode> pm = detail::find_play_mode(mode, last_mode);
  if (!pm) return fail(c, e, "unknown play mode");
  m.play_mode = *pm;
  return c.close() || fail(c, e, "expected ')'");
}

/// (error|warning|ok WHAT REST...)
bool parse_reply(SexpTokenizer& c, Reply& m, ParseError& e) {
  m = Reply{};
  if (c.close()) return true;
  if (!c.text(m.what)) return fail(c, e, "bad reply");
  const std::size_t from = c.offset();
  while (!c.peek_close())
    if (!c.skip_value()) return fail(c, e, "unbalanced reply");
  m.rest = c.slice(from);
  return c.close();
}

/// (change_player_type UNUM [TYPE]) | (change_player_type l|r UNUM goalie)
bool parse_change_player_type(SexpTokenizer& c, ChangePlayerTypeMessage& m, ParseError& e) {
  m = ChangePlayerTypeMessage{};
  std::string_view side;
  if (c.integer(m.unum)) {
    m.has_type = c.integer(m.type_id);
  } else if (c.atom(side) && parse_side(side, m.side)) {
    if (!c.integer(m.unum) || !c.keyword("goalie")) return fail(c, e, "bad goalie change");
    m.goalie_form = true;
  } else {
    return fail(c, e, "bad uniform number");
  }
  return c.close() || fail(c, e, "expected ')'");
}

bool parse_score(SexpTokenizer& c, ScoreMessage& m, ParseError& e) {
  if (!c.integer(m.time) || !c.integer(m.our) || !c.integer(m.their)) return fail(c, e, "bad score");
  return c.close() || fail(c, e, "expected ')'");
}

}  // namespace

Decoder::Decoder() = default;

MessageType Decoder::decode(std::string_view datagram) {
  error_size_ = 0;
  const MessageType t = decode_body(datagram);
  if (t == MessageType::Malformed) ++stats_.malformed;
  else if (t == MessageType::Unknown) ++stats_.unknown;
  ++stats_.by_type[static_cast<std::size_t>(t)];
  return t;
}

MessageType Decoder::parse_body(std::string_view name, SexpTokenizer& c, ParseError& e, bool& ok) {
  MessageType type = MessageType::Unknown;
  switch (name.size()) {
    case 2:
      if (is(name, "ok")) { type = MessageType::Ok; ok = parse_reply(c, reply_, e); }
      break;
    case 3:
      if (is(name, "see")) { type = MessageType::See; ok = detail::parse_see(c, see_, e); }
      break;
    case 4:
      if (is(name, "hear")) { type = MessageType::Hear; ok = detail::parse_hear(c, hear_, e); }
      else if (is(name, "init")) { type = MessageType::Init; ok = parse_init(c, init_, last_play_mode_, e); }
      break;
    case 5:
      if (is(name, "think")) { type = MessageType::Think; ok = c.close() || fail(c, e, "expected ')'"); }
      else if (is(name, "error")) { type = MessageType::Error; ok = parse_reply(c, reply_, e); }
      else if (is(name, "score")) { type = MessageType::Score; ok = parse_score(c, score_, e); }
      break;
    case 7:
      if (is(name, "warning")) { type = MessageType::Warning; ok = parse_reply(c, reply_, e); }
      break;
    case 9:
      if (is(name, "fullstate")) {
        type = MessageType::Fullstate;
        ok = detail::parse_fullstate(c, fullstate_, last_play_mode_, e);
      } else if (is(name, "reconnect")) {
        type = MessageType::Reconnect;
        ok = parse_reconnect(c, init_, last_play_mode_, e);
      }
      break;
    case 10:
      if (is(name, "sense_body")) { type = MessageType::SenseBody; ok = detail::parse_sense_body(c, sense_body_, e); }
      else if (is(name, "see_global")) { type = MessageType::SeeGlobal; ok = detail::parse_see_global(c, see_global_, e); }
      break;
    case 11:
      if (is(name, "player_type")) {
        type = MessageType::PlayerTypeMsg;
        player_type_ = PlayerType{};
        ok = detail::parse_player_type(c, player_type_, stats_.param_errors, e);
        if (ok && player_type_.id >= 0 && player_type_.id < kMaxPlayerTypes)
          player_types_[static_cast<std::size_t>(player_type_.id)] = player_type_;
      }
      break;
    case 12:
      if (is(name, "server_param")) {
        type = MessageType::ServerParam;
        ok = detail::parse_server_params(c, server_params_, stats_.param_errors, e);
      } else if (is(name, "player_param")) {
        type = MessageType::PlayerParam;
        ok = detail::parse_player_params(c, player_params_, stats_.param_errors, e);
      }
      break;
    case 18:
      if (is(name, "change_player_type")) {
        type = MessageType::ChangePlayerType;
        ok = parse_change_player_type(c, change_player_type_, e);
      }
      break;
    default:
      break;
  }
  return type;
}

MessageType Decoder::decode_body(std::string_view datagram) {
  SexpTokenizer c(datagram);
  ParseError e;
  std::string_view name;
  if (!c.open()) {
    const Token t = c.peek();
    set_error("message", t.kind == TokenKind::End ? "empty datagram" : "expected '('", t.text, t.offset);
    return MessageType::Malformed;
  }
  if (!c.atom(name)) {
    const Token t = c.peek();
    set_error("message", "expected message name", t.text, t.offset);
    return MessageType::Malformed;
  }
  bool ok = true;
  const MessageType type = parse_body(name, c, e, ok);
  if (type == MessageType::Unknown) {
    // Still tell well-formed unknown messages apart from garbage.
    if (!c.skip_to_close()) {
      const Token t = c.peek();
      set_error(name, "unbalanced parentheses", t.text, t.offset);
      return MessageType::Malformed;
    }
  } else if (!ok) {
    set_error(name, e.what ? e.what : "malformed", e.token, e.offset);
    return MessageType::Malformed;
  }
  if (!c.at_end()) {
    const Token t = c.peek();
    set_error(name, "trailing data", t.text, t.offset);
    return MessageType::Malformed;
  }
  if (type == MessageType::Unknown) set_error(name, "unknown message", name, 1);
  return type;
}

void Decoder::set_error(std::string_view message, std::string_view what, std::string_view token,
                        std::size_t offset) {
  std::size_t n = 0;
  const auto put = [&](std::string_view s, bool sanitize) {
    for (char ch : s) {
      if (n == error_.size()) return;
      if (sanitize && (static_cast<unsigned char>(ch) < 0x20 || static_cast<unsigned char>(ch) > 0x7e)) ch = '?';
      error_[n++] = ch;
    }
  };
  put(message.substr(0, 24), true);
  put(": ", false);
  put(what, false);
  if (!token.empty()) {
    put(" '", false);
    put(token.substr(0, 24), true);
    put("'", false);
  }
  put(" at byte ", false);
  char digits[24];
  int k = 0;
  do { digits[k++] = static_cast<char>('0' + offset % 10); offset /= 10; } while (offset != 0 && k < 24);
  while (k > 0 && n < error_.size()) error_[n++] = digits[--k];
  error_size_ = n;
}

}  // namespace fullback::protocol
