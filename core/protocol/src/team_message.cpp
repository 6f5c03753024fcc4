#include <fullback/protocol/team_message.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace fullback::protocol {
namespace {

// The 74 characters the server takes in a say (docs/protocol.md, say command).
constexpr std::string_view kAlphabet = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz().+*/?<>_ -";
constexpr std::uint64_t kBase = 74;
constexpr int kDigits = kTeamMessageLength - 1;

constexpr std::uint64_t capacity() {
  std::uint64_t c = 1;
  for (int i = 0; i < kDigits; ++i) c *= kBase;
  return c;
}

/// A quantised value range: lo + step * k, k in [0, count).
struct Field {
  double lo;
  double step;
  std::uint64_t count;
};

constexpr Field kBallX{-57.5, 0.1, 1151};
constexpr Field kBallY{-39.0, 0.1, 781};
constexpr Field kBallV{-3.0, 0.01, 601};
constexpr Field kAge{0.0, 1.0, kTeamMessageMaxAge + 1};
constexpr Field kSpeakerX{-57.5, 0.5, 231};
constexpr Field kSpeakerY{-39.0, 0.5, 157};
constexpr Field kPlayerX{-57.5, 0.25, 461};
constexpr Field kPlayerY{-39.0, 0.25, 313};
constexpr Field kPlayerId{0.0, 1.0, 22};  // ours 1..11 -> 0..10, theirs -> 11..21

constexpr std::uint64_t product(std::initializer_list<Field> fs) {
  std::uint64_t p = 1;
  for (const Field& f : fs) p *= f.count;
  return p;
}
static_assert(product({kBallX, kBallY, kBallV, kBallV, kAge, kSpeakerX, kSpeakerY}) <= capacity(),
              "ball message does not fit in nine base-74 digits");
static_assert(product({kPlayerId, kPlayerX, kPlayerY, kAge, kPlayerId, kPlayerX, kPlayerY, kAge}) <= capacity(),
              "players message does not fit in nine base-74 digits");

std::uint64_t quantize(const Field& f, double v) {
  if (!std::isfinite(v)) v = f.lo;
  const double k = std::round((v - f.lo) / f.step);
  return static_cast<std::uint64_t>(std::clamp(k, 0.0, static_cast<double>(f.count - 1)));
}

double value(const Field& f, std::uint64_t k) { return f.lo + f.step * static_cast<double>(k); }

/// Mixed-radix packing, most significant field first.
class Packer {
 public:
  void put(const Field& f, double v) { n_ = n_ * f.count + quantize(f, v); }
  std::uint64_t number() const { return n_; }

 private:
  std::uint64_t n_ = 0;
};

/// Unpacks in reverse order of packing (least significant field first).
class Unpacker {
 public:
  explicit Unpacker(std::uint64_t n) : n_(n) {}
  double take(const Field& f) {
    const std::uint64_t k = n_ % f.count;
    n_ /= f.count;
    return value(f, k);
  }
  bool exhausted() const { return n_ == 0; }

 private:
  std::uint64_t n_;
};

TeamMessageText to_text(char tag, std::uint64_t n) {
  std::array<char, kTeamMessageLength> chars{};
  chars[0] = tag;
  for (int i = kDigits; i >= 1; --i) {
    chars[static_cast<std::size_t>(i)] = kAlphabet[static_cast<std::size_t>(n % kBase)];
    n /= kBase;
  }
  return TeamMessageText(std::string_view(chars.data(), chars.size()));
}

bool from_text(std::string_view digits, std::uint64_t& n) {
  n = 0;
  for (const char c : digits) {
    const std::size_t d = kAlphabet.find(c);
    if (d == std::string_view::npos) return false;
    n = n * kBase + d;
  }
  return true;
}

int player_id(const HeardPlayer& p) { return (p.ours ? 0 : 11) + std::clamp(p.unum, 1, 11) - 1; }

}  // namespace

TeamMessageText encode_team_message(const TeamMessage& m) {
  Packer p;
  if (m.kind == TeamMessage::Kind::Ball) {
    const HeardBall& b = m.ball;
    p.put(kBallX, b.pos.x);
    p.put(kBallY, b.pos.y);
    p.put(kBallV, b.vel.x);
    p.put(kBallV, b.vel.y);
    p.put(kAge, b.age);
    p.put(kSpeakerX, b.speaker_pos.x);
    p.put(kSpeakerY, b.speaker_pos.y);
    return to_text('b', p.number());
  }
  for (const HeardPlayer& pl : m.players) {
    p.put(kPlayerId, player_id(pl));
    p.put(kPlayerX, pl.pos.x);
    p.put(kPlayerY, pl.pos.y);
    p.put(kAge, pl.age);
  }
  return to_text('p', p.number());
}

std::optional<TeamMessage> decode_team_message(std::string_view text) {
  if (text.size() != static_cast<std::size_t>(kTeamMessageLength)) return std::nullopt;
  std::uint64_t n = 0;
  if (!from_text(text.substr(1), n)) return std::nullopt;
  TeamMessage m;
  Unpacker u(n);
  if (text[0] == 'b') {
    m.kind = TeamMessage::Kind::Ball;
    HeardBall& b = m.ball;
    b.speaker_pos.y = u.take(kSpeakerY);
    b.speaker_pos.x = u.take(kSpeakerX);
    b.age = static_cast<int>(u.take(kAge));
    b.vel.y = u.take(kBallV);
    b.vel.x = u.take(kBallV);
    b.pos.y = u.take(kBallY);
    b.pos.x = u.take(kBallX);
  } else if (text[0] == 'p') {
    m.kind = TeamMessage::Kind::Players;
    for (int i = 1; i >= 0; --i) {
      HeardPlayer& pl = m.players[static_cast<std::size_t>(i)];
      pl.age = static_cast<int>(u.take(kAge));
      pl.pos.y = u.take(kPlayerY);
      pl.pos.x = u.take(kPlayerX);
      const int id = static_cast<int>(u.take(kPlayerId));
      pl.ours = id < 11;
      pl.unum = id % 11 + 1;
    }
  } else {
    return std::nullopt;
  }
  // A number beyond the fields' product is no message of ours.
  if (!u.exhausted()) return std::nullopt;
  return m;
}

}  // namespace fullback::protocol
