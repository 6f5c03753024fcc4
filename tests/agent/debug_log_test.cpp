#include <fullback/agent/log.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

using namespace fullback::agent;

namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(DebugLog, LevelsParse) {
  EXPECT_EQ(parse_log_level("debug"), LogLevel::Debug);
  EXPECT_EQ(parse_log_level("warning"), LogLevel::Warn);
  EXPECT_FALSE(parse_log_level("verbose"));
  EXPECT_EQ(log_level_name(LogLevel::Info), "info");
}

TEST(DebugLog, WritesCycleStampedLinesAtOrAboveItsLevel) {
  const auto dir = std::filesystem::temp_directory_path() / ("fullback-agent-log-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  DebugLog log;
  EXPECT_FALSE(log.enabled(LogLevel::Error));  // closed: nothing is written
  ASSERT_EQ(log.open((dir / "sub").string(), "Team-7.log", LogLevel::Info), "");
  log.set_time(12, 3);
  log.write(LogLevel::Info, "decide", "kick %d", 100);
  log.write(LogLevel::Debug, "see", "not written");
  log.text(LogLevel::Warn, "server", "(error illegal_command_form)");
  log.text(LogLevel::Warn, "raw", "abcdef", 3);
  const std::string path = log.path();
  log.close();
  EXPECT_EQ(read_all(path), "12.3 decide: kick 100\n12.3 server: (error illegal_command_form)\n12.3 raw: abc...\n");
  std::filesystem::remove_all(dir);
}

TEST(DebugLog, BadDirectoryIsAClearError) {
  DebugLog log;
  const std::string err = log.open("/proc/no-such-dir/x", "a.log", LogLevel::Debug);
  EXPECT_NE(err.find("/proc/no-such-dir/x"), std::string::npos) << err;
  EXPECT_FALSE(log.enabled(LogLevel::Error));
}
