#pragma once
// Console log level and the per-player debug text log (cycle-tagged lines, one file per
// player in the log directory, like librcsc's debug logs). A disabled log costs one branch.
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

namespace fullback::agent {

enum class LogLevel : unsigned char { Error, Warn, Info, Debug };

std::optional<LogLevel> parse_log_level(std::string_view name);
std::string_view log_level_name(LogLevel l);

/// Writes "<time>.<stopped> <topic>: text" lines to a file, when open and at or above the level.
class DebugLog {
 public:
  DebugLog() = default;
  DebugLog(const DebugLog&) = delete;
  DebugLog& operator=(const DebugLog&) = delete;
  ~DebugLog();

  /// Opens <dir>/<file_name>, creating the directory. Returns an error text, empty on success.
  std::string open(const std::string& dir, const std::string& file_name, LogLevel level);
  void close();
  bool enabled(LogLevel l) const { return file_ != nullptr && l <= level_; }
  const std::string& path() const { return path_; }

  /// Sets the cycle stamp put in front of every following line.
  void set_time(int time, int stopped) { time_ = time; stopped_ = stopped; }

  /// printf-style line; nothing happens below the level.
  void write(LogLevel l, const char* topic, const char* fmt, ...) __attribute__((format(printf, 4, 5)));
  /// Logs a raw text (e.g. a message) without formatting, cut to `max_chars`.
  void text(LogLevel l, const char* topic, std::string_view text, std::size_t max_chars = 400);
  void flush();

 private:
  std::FILE* file_ = nullptr;
  LogLevel level_ = LogLevel::Info;
  std::string path_;
  int time_ = 0;
  int stopped_ = 0;
};

}  // namespace fullback::agent
