#include <fullback/experiment/match_record.h>

#include <charconv>
#include <fstream>
#include <map>
#include <sstream>

namespace fullback::experiment {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kHeader = "fullback-experiment match 1";

/// The number after "key=" in `line`, if any.
std::optional<double> field(std::string_view line, std::string_view key) {
  std::size_t at = 0;
  while ((at = line.find(key, at)) != std::string_view::npos) {
    const bool starts = at == 0 || line[at - 1] == ' ';
    const std::size_t v = at + key.size();
    if (starts && v < line.size() && line[v] == '=') {
      double x = 0;
      const auto r = std::from_chars(line.data() + v + 1, line.data() + line.size(), x);
      if (r.ec == std::errc{}) return x;
      return std::nullopt;
    }
    at = v;
  }
  return std::nullopt;
}

}  // namespace

TeamLatency read_team_latency(std::string_view console) {
  TeamLatency t;
  double sum50 = 0, sum99 = 0;
  while (!console.empty()) {
    const std::size_t nl = console.find('\n');
    const std::string_view line = console.substr(0, nl);
    console = nl == std::string_view::npos ? std::string_view{} : console.substr(nl + 1);
    if (!line.starts_with("fullback-player ") || line.find(": cycles=") == std::string_view::npos) continue;
    const auto p50 = field(line, "latency_p50_ms");
    const auto p99 = field(line, "latency_p99_ms");
    const auto cycles = field(line, "cycles");
    if (!p50 || !p99 || !cycles || *cycles <= 0) continue;  // never played: no latency to speak of
    ++t.players;
    sum50 += *p50;
    sum99 += *p99;
    if (*p99 > t.max_p99_ms) t.max_p99_ms = *p99;
  }
  if (t.players > 0) {
    t.p50_ms = sum50 / t.players;
    t.p99_ms = sum99 / t.players;
  }
  return t;
}

void apply_contests(const KickContestReport& log, bool arm_on_right, MatchRecord& r) {
  r.contests_read = log.ok;
  if (!log.ok) return;
  r.contests = log.stats.contests;
  r.contests_won = log.stats.won[arm_on_right ? 1 : 0];
  r.contests_lost = log.stats.won[arm_on_right ? 0 : 1];
}

void write_record(const fs::path& file, const MatchRecord& r) {
  const fs::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp);
    const match::MatchResult& m = r.result;
    out << kHeader << '\n'
        << "index " << m.index << '\n'
        << "valid " << (m.valid ? 1 : 0) << '\n'
        << "goals_for " << m.goals_for << '\n'
        << "goals_against " << m.goals_against << '\n'
        << "shots_for " << m.shots_for << '\n'
        << "shots_against " << m.shots_against << '\n'
        << "shots_on_target_for " << m.shots_on_target_for << '\n'
        << "shots_on_target_against " << m.shots_on_target_against << '\n'
        << "arm_on_right " << (m.under_test_on_right ? 1 : 0) << '\n'
        << "disconnects " << m.disconnects << '\n'
        << "cycles " << m.cycles << '\n'
        << "wall_seconds " << m.wall_seconds << '\n'
        << "half_time " << r.half_time_seconds << '\n'
        << "arm_latency " << r.arm_latency.players << ' ' << r.arm_latency.p50_ms << ' ' << r.arm_latency.p99_ms << ' '
        << r.arm_latency.max_p99_ms << '\n'
        << "opponent_latency " << r.opponent_latency.players << ' ' << r.opponent_latency.p50_ms << ' '
        << r.opponent_latency.p99_ms << ' ' << r.opponent_latency.max_p99_ms << '\n'
        << "contests " << (r.contests_read ? 1 : 0) << ' ' << r.contests << ' ' << r.contests_won << ' '
        << r.contests_lost << '\n';
    // Free text last, one line each (newlines flattened).
    auto flat = [](std::string s) {
      for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
      return s;
    };
    out << "server " << flat(r.server) << '\n'
        << "opponent " << flat(r.opponent) << '\n'
        << "invalid_reason " << flat(m.invalid_reason) << '\n'
        << "shots_note " << flat(m.shots_note) << '\n'
        << "end\n";
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, file);
}

std::optional<MatchRecord> read_record(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  std::string line;
  if (!std::getline(in, line) || line != kHeader) return std::nullopt;
  std::map<std::string, std::string> kv;
  bool ended = false;
  while (std::getline(in, line)) {
    if (line == "end") { ended = true; break; }
    const std::size_t sp = line.find(' ');
    kv[line.substr(0, sp)] = sp == std::string::npos ? "" : line.substr(sp + 1);
  }
  if (!ended) return std::nullopt;
  MatchRecord r;
  match::MatchResult& m = r.result;
  try {
    auto i = [&](const char* k) { return std::stoi(kv.at(k)); };
    m.index = i("index");
    m.valid = i("valid") != 0;
    m.goals_for = i("goals_for");
    m.goals_against = i("goals_against");
    m.shots_for = i("shots_for");
    m.shots_against = i("shots_against");
    m.shots_on_target_for = i("shots_on_target_for");
    m.shots_on_target_against = i("shots_on_target_against");
    m.under_test_on_right = i("arm_on_right") != 0;
    m.disconnects = i("disconnects");
    m.cycles = i("cycles");
    m.wall_seconds = std::stod(kv.at("wall_seconds"));
    r.half_time_seconds = i("half_time");
    auto latency = [&](const char* k, TeamLatency& t) {
      std::istringstream ss(kv.at(k));
      if (!(ss >> t.players >> t.p50_ms >> t.p99_ms >> t.max_p99_ms)) throw std::invalid_argument(k);
    };
    latency("arm_latency", r.arm_latency);
    latency("opponent_latency", r.opponent_latency);
    std::istringstream cs(kv.at("contests"));
    int read = 0;
    if (!(cs >> read >> r.contests >> r.contests_won >> r.contests_lost)) return std::nullopt;
    r.contests_read = read != 0;
    r.server = kv.at("server");
    r.opponent = kv.at("opponent");
    m.invalid_reason = kv.at("invalid_reason");
    m.shots_note = kv.at("shots_note");
  } catch (const std::exception&) {
    return std::nullopt;
  }
  return r;
}

}  // namespace fullback::experiment
