#include <fullback/sdk/json_text.h>

#include <gtest/gtest.h>

namespace fullback {
namespace {

TEST(JsonText, QuotesAndBackslashesAreEscapedAndTheLiteralIsQuoted) {
  EXPECT_EQ(json_string(R"(a "b" \c)"), R"("a \"b\" \\c")");
  EXPECT_EQ(json_string(""), R"("")");
}

TEST(JsonText, ControlCharactersNeverReachTheOutputRaw) {
  EXPECT_EQ(json_string("l1\nl2\tx\r\x01\x1f"), R"("l1\nl2\tx\u000d\u0001\u001f")");
  EXPECT_EQ(json_string(std::string_view("a\0b", 3)), R"("a\u0000b")");
}

TEST(JsonText, Utf8PassesUnchanged) {
  EXPECT_EQ(json_string("Ümit ⚽"), "\"Ümit ⚽\"");
}

TEST(JsonText, OnlyTheHtmlScriptFormEscapesTheLessThanSign) {
  EXPECT_EQ(json_string("</script>"), R"("</script>")");
  EXPECT_EQ(json_string("</script>", JsonEscape::ForHtmlScript), R"("\u003c/script>")");
}

TEST(JsonText, AppendKeepsWhatIsThere) {
  std::string out = "{\"k\": ";
  append_json_string(out, "v");
  EXPECT_EQ(out, R"({"k": "v")");
}

}  // namespace
}  // namespace fullback
