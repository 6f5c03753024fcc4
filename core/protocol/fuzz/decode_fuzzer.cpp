// libFuzzer harness: any datagram must decode without crashing, reading out of bounds or
// breaking the decoder's invariants (counts within capacity, error text for bad input).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <fullback/protocol/decoder.h>
#include <fullback/protocol/sexp_tokenizer.h>

namespace {

void check(bool ok) {
  if (!ok) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace fullback::protocol;
  const std::string_view in(reinterpret_cast<const char*>(data), size);
  // One decoder for the whole run, as in a real client: state carried between messages
  // (parameters, the play-mode cache) is fuzzed too.
  static Decoder decoder;
  const MessageType t = decoder.decode(in);
  check(static_cast<int>(t) < static_cast<int>(MessageType::Count_));
  if (t == MessageType::Malformed || t == MessageType::Unknown) check(!decoder.last_error().empty());
  else check(decoder.last_error().empty());
  switch (t) {
    case MessageType::See: {
      const SeeMessage& s = decoder.see();
      check(s.landmark_count >= 0 && s.landmark_count <= static_cast<int>(s.landmarks.size()));
      check(s.player_count >= 0 && s.player_count <= static_cast<int>(s.players.size()));
      check(s.line_count >= 0 && s.line_count <= static_cast<int>(s.lines.size()));
      for (int i = 0; i < s.landmark_count; ++i)
        check(s.landmarks[i].id >= kLandmarkUnknown && s.landmarks[i].id < kLandmarkCount);
      break;
    }
    case MessageType::Fullstate:
      check(decoder.fullstate().player_count <= static_cast<int>(decoder.fullstate().players.size()));
      break;
    case MessageType::SeeGlobal:
      check(decoder.see_global().player_count <= static_cast<int>(decoder.see_global().players.size()));
      break;
    case MessageType::Hear: {
      // The text view must lie inside the input.
      const std::string_view text = decoder.hear().text;
      check(text.empty() || (text.data() >= in.data() && text.data() + text.size() <= in.data() + in.size()));
      break;
    }
    default:
      break;
  }
  // The tokenizer alone must walk any input to its end.
  SexpTokenizer tok(in);
  std::size_t tokens = 0;
  for (Token k = tok.next(); k.kind != TokenKind::End && k.kind != TokenKind::Error; k = tok.next()) {
    check(k.offset < size);
    ++tokens;
  }
  check(tokens <= size);
  return 0;
}
