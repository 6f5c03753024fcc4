#pragma once
// Zero-copy S-expression tokenizer for rcssserver datagrams. It walks the buffer in place:
// tokens are views into the input, nothing is allocated, and every read is bounds-checked,
// so any byte sequence is safe to feed it. Nesting is never followed recursively.
#include <array>
#include <charconv>
#include <cstring>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string_view>
#include <system_error>

namespace fullback::protocol {

enum class TokenKind : std::uint8_t {
  Open,    ///< (
  Close,   ///< )
  Atom,    ///< a bare word or number: play_on, -12.5, l
  String,  ///< "quoted text"; the token text excludes the quotes
  End,     ///< only whitespace left
  Error,   ///< unterminated string
};

struct Token {
  TokenKind kind = TokenKind::End;
  std::string_view text;
  std::size_t offset = 0;  ///< byte offset of the token's first character in the input
};

namespace detail {
enum : std::uint8_t { kAtomChar = 0, kSpace = 1, kOpen = 2, kClose = 3, kQuote = 4 };
constexpr std::array<std::uint8_t, 256> make_char_classes() {
  std::array<std::uint8_t, 256> t{};
  t[static_cast<unsigned char>(' ')] = kSpace;
  t[static_cast<unsigned char>('\t')] = kSpace;
  t[static_cast<unsigned char>('\n')] = kSpace;
  t[static_cast<unsigned char>('\r')] = kSpace;
  t[static_cast<unsigned char>('(')] = kOpen;
  t[static_cast<unsigned char>(')')] = kClose;
  t[static_cast<unsigned char>('"')] = kQuote;
  return t;
}
inline constexpr std::array<std::uint8_t, 256> kCharClass = make_char_classes();
inline constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                    1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                    1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
constexpr std::uint8_t char_class(char c) { return kCharClass[static_cast<unsigned char>(c)]; }
}  // namespace detail

namespace detail {
/// Exact fast path for decimal numbers: up to 15 digits and a decimal exponent
/// within +-22, so mantissa and power of ten are both exact doubles and one multiplication
/// or division gives the correctly rounded result (the same bits as std::from_chars).
/// Returns the end of the number, or nullptr when the text needs the general path.
inline const char* scan_decimal(const char* p, const char* end, double& out) noexcept {
  if (p == end) return nullptr;
  bool neg = false;
  if (*p == '-') { neg = true; ++p; }
  // At most 15 digits in all (leading zeros included) keeps the mantissa below 2^53.
  std::uint64_t mant = 0;
  const char* const int_begin = p;
  while (p != end && static_cast<unsigned>(*p - '0') < 10u) {
    mant = mant * 10 + static_cast<unsigned>(*p - '0');
    ++p;
  }
  std::ptrdiff_t digits = p - int_begin;
  int frac = 0;
  if (p != end && *p == '.') {
    ++p;
    const char* const frac_begin = p;
    while (p != end && static_cast<unsigned>(*p - '0') < 10u) {
      mant = mant * 10 + static_cast<unsigned>(*p - '0');
      ++p;
    }
    frac = static_cast<int>(p - frac_begin < 100 ? p - frac_begin : 100);
    digits += p - frac_begin;
  }
  if (digits == 0 || digits > 15) return nullptr;
  int exp10 = -frac;
  if (p != end && (*p == 'e' || *p == 'E')) {
    ++p;
    bool eneg = false;
    if (p != end && (*p == '-' || *p == '+')) { eneg = *p == '-'; ++p; }
    int e = 0, edigits = 0;
    while (p != end && static_cast<unsigned>(*p - '0') < 10u && edigits < 4) {
      e = e * 10 + (*p - '0');
      ++edigits;
      ++p;
    }
    if (edigits == 0) return nullptr;
    exp10 += eneg ? -e : e;
  }
  if (exp10 < -22 || exp10 > 22) return nullptr;
  const double m = static_cast<double>(mant);
  const double v = exp10 < 0 ? m / kPow10[-exp10] : m * kPow10[exp10];
  out = neg ? -v : v;
  return p;
}
}  // namespace detail

/// Parses a whole token as a finite double: the exact fast path above, else std::from_chars.
/// NaN/inf text and out-of-range values are rejected.
inline bool parse_double(std::string_view s, double& out) noexcept {
  const char* const end = s.data() + s.size();
  double v = 0;
  if (detail::scan_decimal(s.data(), end, v) == end) {
    out = v;
    return true;
  }
  // from_chars also accepts "nan"/"inf", which no server sends: reject anything non-finite.
  const auto [ptr, ec] = std::from_chars(s.data(), end, v, std::chars_format::general);
  if (ec != std::errc{} || ptr != end || !std::isfinite(v)) return false;
  out = v;
  return true;
}

/// Parses a whole token as an int (optional '-', decimal digits only, no overflow).
inline bool parse_int(std::string_view s, int& out) noexcept {
  const char* p = s.data();
  const char* const end = p + s.size();
  if (p == end) return false;
  bool neg = false;
  if (*p == '-') { neg = true; ++p; }
  if (p == end || end - p > 10) return false;
  std::int64_t v = 0;
  for (; p != end; ++p) {
    const unsigned d = static_cast<unsigned>(*p - '0');
    if (d >= 10u) return false;
    v = v * 10 + d;
  }
  if (neg) v = -v;
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) return false;
  out = static_cast<int>(v);
  return true;
}

/// Token equality with a literal; the constant length lets the compiler inline the compare.
template <std::size_t N>
inline bool is(std::string_view s, const char (&word)[N]) noexcept {
  return s.size() == N - 1 && std::memcmp(s.data(), word, N - 1) == 0;
}

/// True when the token looks like the start of a number (digit, '-', '+' or '.').
constexpr bool looks_numeric(std::string_view s) {
  if (s.empty()) return false;
  const char c = s[0];
  return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
}

/// Cursor over one datagram. Trailing NUL bytes are ignored; spaces, tabs, CR and LF
/// separate tokens. Typed helpers (open, close, atom, number, ...) consume a token only when
/// it has the expected kind, so parsers can try alternatives without backtracking.
class SexpTokenizer {
 public:
  explicit SexpTokenizer(std::string_view input) noexcept : begin_(input.data()), p_(input.data()) {
    std::size_t n = input.size();
    while (n > 0 && input[n - 1] == '\0') --n;
    end_ = begin_ + n;
  }

  std::string_view input() const noexcept { return {begin_, static_cast<std::size_t>(end_ - begin_)}; }
  std::size_t offset() const noexcept { return static_cast<std::size_t>(p_ - begin_); }

  /// Returns the next token and consumes it.
  Token next() noexcept {
    Token t = peek();
    advance(t);
    return t;
  }

  /// Consumes a token obtained from peek() (no re-scan).
  void consume(const Token& t) noexcept { advance(t); }

  /// Returns the next token without consuming it.
  Token peek() noexcept {
    skip_space();
    Token t;
    t.offset = offset();
    if (p_ == end_) return t;
    switch (detail::char_class(*p_)) {
      case detail::kOpen: t.kind = TokenKind::Open; t.text = {p_, 1}; return t;
      case detail::kClose: t.kind = TokenKind::Close; t.text = {p_, 1}; return t;
      case detail::kQuote: {
        const char* q = p_ + 1;
        while (q != end_ && *q != '"') ++q;
        if (q == end_) { t.kind = TokenKind::Error; t.text = {p_, static_cast<std::size_t>(end_ - p_)}; return t; }
        t.kind = TokenKind::String;
        t.text = {p_ + 1, static_cast<std::size_t>(q - p_ - 1)};
        return t;
      }
      default: {
        const char* q = p_ + 1;
        while (q != end_ && detail::char_class(*q) == detail::kAtomChar) ++q;
        t.kind = TokenKind::Atom;
        t.text = {p_, static_cast<std::size_t>(q - p_)};
        return t;
      }
    }
  }

  /// True when nothing but whitespace is left.
  bool at_end() noexcept { skip_space(); return p_ == end_; }

  bool open() noexcept { return consume_char('('); }
  bool close() noexcept { return consume_char(')'); }
  bool peek_open() noexcept { skip_space(); return p_ != end_ && *p_ == '('; }
  bool peek_close() noexcept { skip_space(); return p_ != end_ && *p_ == ')'; }

  /// A bare word (also numbers, which are atoms too).
  bool atom(std::string_view& out) noexcept {
    skip_space();
    if (p_ == end_ || detail::char_class(*p_) != detail::kAtomChar) return false;
    const char* q = p_ + 1;
    while (q != end_ && detail::char_class(*q) == detail::kAtomChar) ++q;
    out = {p_, static_cast<std::size_t>(q - p_)};
    p_ = q;
    return true;
  }

  /// A quoted string (without its quotes) or a bare word.
  bool text(std::string_view& out) noexcept {
    const Token t = peek();
    if (t.kind != TokenKind::Atom && t.kind != TokenKind::String) return false;
    out = t.text;
    advance(t);
    return true;
  }

  /// A finite number; leaves the cursor unchanged when the next token is not one.
  bool number(double& out) noexcept {
    skip_space();
    const char* q = detail::scan_decimal(p_, end_, out);
    if (q != nullptr && (q == end_ || detail::char_class(*q) != detail::kAtomChar)) {
      p_ = q;
      return true;
    }
    const char* save = p_;
    std::string_view a;
    if (atom(a) && parse_double(a, out)) return true;
    p_ = save;
    return false;
  }

  bool integer(int& out) noexcept {
    skip_space();
    // Fast path: up to 9 digits, then a delimiter.
    const char* q = p_;
    const bool neg = q != end_ && *q == '-';
    q += neg;
    int v = 0, n = 0;
    while (q != end_ && static_cast<unsigned>(*q - '0') < 10u && n < 9) { v = v * 10 + (*q - '0'); ++q; ++n; }
    if (n > 0 && (q == end_ || detail::char_class(*q) != detail::kAtomChar)) {
      out = neg ? -v : v;
      p_ = q;
      return true;
    }
    const char* save = p_;
    std::string_view a;
    if (atom(a) && parse_int(a, out)) return true;
    p_ = save;
    return false;
  }

  /// Consumes the given keyword if it is the next atom.
  template <std::size_t N>
  bool keyword(const char (&word)[N]) noexcept {
    const char* save = p_;
    std::string_view a;
    if (atom(a) && is(a, word)) return true;
    p_ = save;
    return false;
  }
  bool keyword(std::string_view word) noexcept {
    const char* save = p_;
    std::string_view a;
    if (atom(a) && a == word) return true;  // runtime word: plain compare
    p_ = save;
    return false;
  }

  /// Skips one value: an atom, a string, or a balanced list. False on ')' / end / error.
  bool skip_value() noexcept {
    const Token t = peek();
    switch (t.kind) {
      case TokenKind::Atom:
      case TokenKind::String: advance(t); return true;
      case TokenKind::Open: advance(t); return skip_to_close();
      default: return false;
    }
  }

  /// Skips values up to and including the ')' that closes the list the cursor is in.
  /// Iterative (no recursion), so deeply nested input cannot exhaust the stack.
  bool skip_to_close() noexcept {
    std::size_t depth = 1;
    while (true) {
      const Token t = peek();
      switch (t.kind) {
        case TokenKind::Open: ++depth; break;
        case TokenKind::Close: if (--depth == 0) { advance(t); return true; } break;
        case TokenKind::Atom:
        case TokenKind::String: break;
        case TokenKind::End:
        case TokenKind::Error: return false;
      }
      advance(t);
    }
  }

  /// Raw text from `from` (an offset) to the current position, trimmed of whitespace.
  std::string_view slice(std::size_t from) const noexcept {
    const char* a = begin_ + from;
    const char* b = p_;
    while (a < b && detail::char_class(*a) == detail::kSpace) ++a;
    while (b > a && detail::char_class(b[-1]) == detail::kSpace) --b;
    return {a, static_cast<std::size_t>(b - a)};
  }

 private:
  void skip_space() noexcept {
    while (p_ != end_ && detail::char_class(*p_) == detail::kSpace) ++p_;
  }
  bool consume_char(char c) noexcept {
    skip_space();
    if (p_ != end_ && *p_ == c) { ++p_; return true; }
    return false;
  }
  void advance(const Token& t) noexcept {
    switch (t.kind) {
      case TokenKind::Open:
      case TokenKind::Close: ++p_; break;
      case TokenKind::Atom: p_ = t.text.data() + t.text.size(); break;
      case TokenKind::String: p_ = t.text.data() + t.text.size() + 1; break;
      case TokenKind::Error: p_ = end_; break;
      case TokenKind::End: break;
    }
  }

  const char* begin_;
  const char* p_;
  const char* end_;
};

}  // namespace fullback::protocol
