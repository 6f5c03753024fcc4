#include <fullback/agent/log.h>

#include <cstdarg>
#include <filesystem>
#include <system_error>

namespace fullback::agent {

std::optional<LogLevel> parse_log_level(std::string_view name) {
  if (name == "error") return LogLevel::Error;
  if (name == "warn" || name == "warning") return LogLevel::Warn;
  if (name == "info") return LogLevel::Info;
  if (name == "debug") return LogLevel::Debug;
  return std::nullopt;
}

std::string_view log_level_name(LogLevel l) {
  switch (l) {
    case LogLevel::Error: return "error";
    case LogLevel::Warn: return "warn";
    case LogLevel::Info: return "info";
    case LogLevel::Debug: return "debug";
  }
  return "?";
}

DebugLog::~DebugLog() { close(); }

std::string DebugLog::open(const std::string& dir, const std::string& file_name, LogLevel level) {
  close();
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return "cannot create log directory '" + dir + "': " + ec.message();
  path_ = (std::filesystem::path(dir) / file_name).string();
  file_ = std::fopen(path_.c_str(), "w");
  if (!file_) return "cannot open log file '" + path_ + "'";
  level_ = level;
  return {};
}

void DebugLog::close() {
  if (file_) std::fclose(file_);
  file_ = nullptr;
}

void DebugLog::write(LogLevel l, const char* topic, const char* fmt, ...) {
  if (!enabled(l)) return;
  std::fprintf(file_, "%d.%d %s: ", time_, stopped_, topic);
  va_list ap;
  va_start(ap, fmt);
  std::vfprintf(file_, fmt, ap);
  va_end(ap);
  std::fputc('\n', file_);
}

void DebugLog::text(LogLevel l, const char* topic, std::string_view text, std::size_t max_chars) {
  if (!enabled(l)) return;
  const std::size_t n = text.size() < max_chars ? text.size() : max_chars;
  std::fprintf(file_, "%d.%d %s: %.*s%s\n", time_, stopped_, topic, static_cast<int>(n), text.data(),
               n < text.size() ? "..." : "");
}

void DebugLog::flush() {
  if (file_) std::fflush(file_);
}

}  // namespace fullback::agent
