#include <gtest/gtest.h>

#include <charconv>
#include <cstring>
#include <random>
#include <string>

#include <fullback/protocol/sexp_tokenizer.h>

namespace fullback::protocol {
namespace {

TEST(SexpTokenizer, TokensWithQuotedParenthesesAndStrayWhitespace) {
  static constexpr char raw[] = "  (say \t\"a (b) c\"\r\n x-1 )\0\0";
  const std::string in(raw, sizeof raw - 1);  // keeps the two trailing NULs
  ASSERT_EQ(in.size(), 27u);
  SexpTokenizer t(in);
  Token k = t.next();
  EXPECT_EQ(k.kind, TokenKind::Open);
  EXPECT_EQ(k.offset, 2u);
  k = t.next();
  EXPECT_EQ(k.kind, TokenKind::Atom);
  EXPECT_EQ(k.text, "say");
  k = t.next();
  EXPECT_EQ(k.kind, TokenKind::String);
  EXPECT_EQ(k.text, "a (b) c");
  k = t.next();
  EXPECT_EQ(k.kind, TokenKind::Atom);
  EXPECT_EQ(k.text, "x-1");
  EXPECT_EQ(t.next().kind, TokenKind::Close);
  EXPECT_TRUE(t.at_end());  // trailing NULs are not content
  EXPECT_EQ(t.next().kind, TokenKind::End);
}

TEST(SexpTokenizer, UnterminatedStringIsAnError) {
  SexpTokenizer t("(say \"abc");
  EXPECT_TRUE(t.open());
  EXPECT_TRUE(t.keyword("say"));
  EXPECT_EQ(t.peek().kind, TokenKind::Error);
  EXPECT_FALSE(t.skip_value());
}

TEST(SexpTokenizer, TypedHelpersDoNotConsumeOnMismatch) {
  SexpTokenizer t("(abc 12 -3.5 x)");
  ASSERT_TRUE(t.open());
  double v = 0;
  int i = 0;
  EXPECT_FALSE(t.number(v));
  EXPECT_FALSE(t.keyword("abd"));
  EXPECT_TRUE(t.keyword("abc"));
  EXPECT_TRUE(t.integer(i));
  EXPECT_EQ(i, 12);
  EXPECT_FALSE(t.integer(i));  // -3.5 is not an int
  EXPECT_TRUE(t.number(v));
  EXPECT_DOUBLE_EQ(v, -3.5);
  EXPECT_FALSE(t.number(v));
  EXPECT_TRUE(t.skip_value());
  EXPECT_TRUE(t.close());
  EXPECT_TRUE(t.at_end());
}

TEST(SexpTokenizer, SkipToCloseIsIterativeOnDeepNesting) {
  std::string deep(100000, '(');
  deep += std::string(100000, ')');
  SexpTokenizer t(deep);
  ASSERT_TRUE(t.open());
  EXPECT_TRUE(t.skip_to_close());
  EXPECT_TRUE(t.at_end());
  const std::string open_only(1000, '(');
  SexpTokenizer u(open_only);
  ASSERT_TRUE(u.open());
  EXPECT_FALSE(u.skip_to_close());
}

TEST(ParseNumber, MatchesFromCharsBitForBit) {
  // The fast decimal path must give exactly what from_chars gives.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mag(-7, 6);
  char buf[64];
  for (int i = 0; i < 200000; ++i) {
    const double x = (rng() & 1 ? -1 : 1) * std::pow(10.0, mag(rng));
    const int prec = 1 + static_cast<int>(rng() % 17);
    const int n = std::snprintf(buf, sizeof buf, (rng() & 1) ? "%.*g" : "%.*f", prec, x);
    const std::string_view s(buf, static_cast<std::size_t>(n));
    double ref = 0, got = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), ref);
    ASSERT_EQ(r.ptr, s.data() + s.size()) << s;
    ASSERT_TRUE(parse_double(s, got)) << s;
    ASSERT_EQ(std::memcmp(&ref, &got, sizeof ref), 0) << s;
  }
}

TEST(ParseNumber, ServerFormsAndRejects) {
  double v = 1;
  ASSERT_TRUE(parse_double("-0", v));
  EXPECT_TRUE(std::signbit(v));
  ASSERT_TRUE(parse_double("5.8783e-18", v));
  EXPECT_DOUBLE_EQ(v, 5.8783e-18);
  ASSERT_TRUE(parse_double("-2.2838e-05", v));
  EXPECT_DOUBLE_EQ(v, -2.2838e-05);
  ASSERT_TRUE(parse_double(".5", v));
  EXPECT_DOUBLE_EQ(v, 0.5);
  ASSERT_TRUE(parse_double("130600", v));
  EXPECT_DOUBLE_EQ(v, 130600);
  ASSERT_TRUE(parse_double("12345678901234567890", v));  // long mantissa: slow path
  EXPECT_DOUBLE_EQ(v, 12345678901234567890.0);
  for (const char* bad : {"", "-", ".", "nan", "NaN", "inf", "-inf", "1e999", "1.2.3", "12a", "0x10", "+"})
    EXPECT_FALSE(parse_double(bad, v)) << bad;
  int i = 0;
  EXPECT_TRUE(parse_int("-2147483648", i));
  EXPECT_EQ(i, -2147483647 - 1);
  EXPECT_FALSE(parse_int("2147483648", i));
  EXPECT_FALSE(parse_int("99999999999", i));
  EXPECT_FALSE(parse_int("1.0", i));
  EXPECT_FALSE(parse_int("-", i));
}

}  // namespace
}  // namespace fullback::protocol
