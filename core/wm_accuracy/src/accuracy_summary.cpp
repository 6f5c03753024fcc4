#include <fullback/wm_accuracy/accuracy_summary.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <sstream>

namespace fullback::wm_accuracy {

ErrorStats error_stats(std::vector<double> v) {
  ErrorStats s;
  s.n = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  auto q = [&](double p) {
    const double idx = p * static_cast<double>(v.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(std::floor(idx));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (v[hi] - v[lo]) * (idx - static_cast<double>(lo));
  };
  s.median = q(0.5);
  s.p95 = q(0.95);
  return s;
}

int distance_band(double d) { return d < 10 ? 0 : d < 20 ? 1 : d < 40 ? 2 : 3; }
const char* band_name(int b) {
  static constexpr const char* kNames[kBandCount] = {"0-10", "10-20", "20-40", "40+"};
  return kNames[std::clamp(b, 0, kBandCount - 1)];
}

AccuracySummary summarize(const std::vector<world::AccuracyRow>& rows) {
  using K = world::AccuracyRow::Kind;
  std::vector<double> self_pos, self_pos_seen, self_body, self_vel;
  std::vector<double> ball_pos[kBandCount], ball_seen[kBandCount], ball_vel[kBandCount];
  std::vector<double> pl_seen[kBandCount], pl_seen_id[kBandCount], pl_known[kBandCount];
  std::size_t pl_total[kBandCount] = {};
  AccuracySummary s;
  for (const auto& r : rows) {
    const int b = distance_band(r.true_dist);
    switch (r.kind) {
      case K::Self:
        ++s.cycles;
        self_pos.push_back(r.pos_err);
        if (r.pos_count == 0) self_pos_seen.push_back(r.pos_err);
        self_body.push_back(r.body_err);
        self_vel.push_back(r.vel_err);
        break;
      case K::Ball:
        if (r.pos_err < 0) break;
        ball_pos[b].push_back(r.pos_err);
        if (r.pos_count == 0) ball_seen[b].push_back(r.pos_err);
        ball_vel[b].push_back(r.vel_err);
        break;
      case K::Player:
        ++pl_total[b];
        if (r.pos_err < 0) break;
        pl_known[b].push_back(r.pos_err);
        if (r.pos_count == 0) pl_seen[b].push_back(r.pos_err);
        if (r.pos_count == 0 && r.identified) pl_seen_id[b].push_back(r.pos_err);
        break;
    }
  }
  s.self_pos = error_stats(self_pos);
  s.self_pos_seen = error_stats(self_pos_seen);
  s.self_body = error_stats(self_body);
  s.self_vel = error_stats(self_vel);
  for (int b = 0; b < kBandCount; ++b) {
    s.ball_pos[b] = error_stats(ball_pos[b]);
    s.ball_pos_seen[b] = error_stats(ball_seen[b]);
    s.ball_vel[b] = error_stats(ball_vel[b]);
    s.player_pos_seen[b] = error_stats(pl_seen[b]);
    s.player_pos_seen_identified[b] = error_stats(pl_seen_id[b]);
    s.player_pos_known[b] = error_stats(pl_known[b]);
    s.player_coverage[b] = pl_total[b] ? static_cast<double>(pl_known[b].size()) / static_cast<double>(pl_total[b]) : 0.0;
  }
  return s;
}

void print_summary(std::ostream& os, const AccuracySummary& s) {
  char buf[160];
  auto line = [&](const char* what, const char* band, const ErrorStats& e) {
    std::snprintf(buf, sizeof buf, "%-34s %-6s %7zu %9.3f %9.3f %9.3f\n", what, band, e.n, e.mean, e.median, e.p95);
    os << buf;
  };
  os << "cycles: " << s.cycles << "\n";
  std::snprintf(buf, sizeof buf, "%-34s %-6s %7s %9s %9s %9s\n", "quantity", "band", "n", "mean", "median", "p95");
  os << buf;
  line("self position (m)", "all", s.self_pos);
  line("self position, localized now (m)", "all", s.self_pos_seen);
  line("self body (deg)", "all", s.self_body);
  line("self velocity (m/cycle)", "all", s.self_vel);
  for (int b = 0; b < kBandCount; ++b) line("ball position (m)", band_name(b), s.ball_pos[b]);
  for (int b = 0; b < kBandCount; ++b) line("ball position, seen now (m)", band_name(b), s.ball_pos_seen[b]);
  for (int b = 0; b < kBandCount; ++b) line("ball velocity (m/cycle)", band_name(b), s.ball_vel[b]);
  for (int b = 0; b < kBandCount; ++b) line("players seen now (m)", band_name(b), s.player_pos_seen[b]);
  for (int b = 0; b < kBandCount; ++b) line("players seen now, by number (m)", band_name(b), s.player_pos_seen_identified[b]);
  for (int b = 0; b < kBandCount; ++b) line("players with any estimate (m)", band_name(b), s.player_pos_known[b]);
  for (int b = 0; b < kBandCount; ++b) {
    std::snprintf(buf, sizeof buf, "%-34s %-6s %7.1f%%\n", "players with an estimate (share)", band_name(b), 100.0 * s.player_coverage[b]);
    os << buf;
  }
}

bool read_accuracy_csv(const std::string& path, std::vector<world::AccuracyRow>& rows, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = "cannot open '" + path + "'";
    return false;
  }
  std::string line;
  int no = 0;
  while (std::getline(in, line)) {
    ++no;
    if (no == 1 && line.rfind("time,", 0) == 0) continue;
    if (line.empty()) continue;
    std::istringstream ls(line);
    // 11 fields in files written before the play_on column existed (play_on unknown: kept).
    std::string f[12];
    int k = 0;
    while (k < 12 && std::getline(ls, f[k], ',')) ++k;
    if (k != 11 && k != 12) {
      error = path + ":" + std::to_string(no) + ": expected 11 or 12 fields, got " + std::to_string(k);
      return false;
    }
    world::AccuracyRow r;
    try {
      r.time = std::stoi(f[0]);
      if (f[1] == "self") r.kind = world::AccuracyRow::Kind::Self;
      else if (f[1] == "ball") r.kind = world::AccuracyRow::Kind::Ball;
      else if (f[1] == "player") r.kind = world::AccuracyRow::Kind::Player;
      else {
        error = path + ":" + std::to_string(no) + ": unknown kind '" + f[1] + "'";
        return false;
      }
      if (!f[2].empty() && (f[2][0] == 'l' || f[2][0] == 'r') && f[2].size() > 1) {
        r.side = f[2][0] == 'l' ? Side::Left : Side::Right;
        r.unum = std::stoi(f[2].substr(1));
      }
      r.seen = f[3] == "1";
      r.identified = f[4] == "1";
      r.true_dist = std::stod(f[5]);
      r.pos_count = std::stoi(f[6]);
      r.vel_count = std::stoi(f[7]);
      r.pos_err = std::stod(f[8]);
      r.vel_err = std::stod(f[9]);
      r.body_err = std::stod(f[10]);
      r.play_on = k < 12 || f[11] == "1";
    } catch (const std::exception&) {
      error = path + ":" + std::to_string(no) + ": bad number";
      return false;
    }
    rows.push_back(r);
  }
  return true;
}

}  // namespace fullback::wm_accuracy
