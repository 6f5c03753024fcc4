#include <fullback/replay/belief_log.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <fullback/replay/column_codec.h>

namespace fullback::replay {
namespace {

/// Space-separated fields of one line.
class Fields {
 public:
  explicit Fields(std::string_view s) : s_(s) {}
  bool next(std::string_view& out) {
    while (i_ < s_.size() && s_[i_] == ' ') ++i_;
    const std::size_t b = i_;
    while (i_ < s_.size() && s_[i_] != ' ') ++i_;
    out = s_.substr(b, i_ - b);
    return i_ > b;
  }
  bool number(double& v) {
    std::string_view t;
    if (!next(t)) return false;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    return r.ec == std::errc{} && r.ptr == t.data() + t.size() && std::isfinite(v);
  }
  bool integer(int& v) {
    std::string_view t;
    if (!next(t)) return false;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    return r.ec == std::errc{} && r.ptr == t.data() + t.size();
  }
  bool done() {
    std::string_view t;
    return !next(t);
  }

 private:
  std::string_view s_;
  std::size_t i_ = 0;
};

std::int32_t q(double v, double scale) {
  return static_cast<std::int32_t>(std::lround(std::clamp(v, -1e5, 1e5) * scale));
}

/// One record line into a row (and its anonymous players); false when malformed.
bool parse_record(std::string_view line, std::int32_t* row, std::vector<ObserverBeliefs::Anonymous>& anon) {
  using O = ObserverBeliefs;
  Fields f(line);
  int time = 0, view = 0, self_count = 0, ball_count = 0, receiver = 0, n = 0;
  double sx = 0, sy = 0, body = 0, neck = 0, bx = 0, by = 0;
  if (!f.integer(time) || !f.number(sx) || !f.number(sy) || !f.number(body) || !f.number(neck) || !f.integer(view) ||
      !f.integer(self_count) || !f.number(bx) || !f.number(by) || !f.integer(ball_count) || !f.integer(receiver) ||
      !f.integer(n) || n < 0 || n > 64)
    return false;
  row[O::Time] = time;
  row[O::SelfX] = q(sx, 100);
  row[O::SelfY] = q(sy, 100);
  row[O::Body] = q(body, 10);
  row[O::Neck] = q(neck, 10);
  row[O::View] = view;
  row[O::SelfCount] = self_count;
  row[O::BallX] = q(bx, 100);
  row[O::BallY] = q(by, 100);
  row[O::BallCount] = ball_count;
  row[O::Receiver] = receiver;
  for (int s = 0; s < O::kSlots; ++s) row[O::slot_column(s) + 2] = -1;
  for (int i = 0; i < n; ++i) {
    std::string_view id;
    double x = 0, y = 0;
    int count = 0;
    if (!f.next(id) || id.size() < 2 || !f.number(x) || !f.number(y) || !f.integer(count)) return false;
    int unum = 0;
    const auto r = std::from_chars(id.data() + 1, id.data() + id.size(), unum);
    if (r.ec != std::errc{} || r.ptr != id.data() + id.size() || unum < 0 || unum > 11) return false;
    const char side = id[0];
    if (side != 'l' && side != 'r' && side != 'n') return false;
    if (unum > 0 && side != 'n') {
      const int s = (side == 'r' ? 11 : 0) + unum - 1;
      row[O::slot_column(s)] = q(x, 10);
      row[O::slot_column(s) + 1] = q(y, 10);
      row[O::slot_column(s) + 2] = count;
    } else {
      anon.push_back({side == 'l' ? 0 : side == 'r' ? 1 : 2, q(x, 10), q(y, 10), count});
    }
  }
  return f.done();
}

}  // namespace

bool load_belief_file(const std::string& path, ObserverBeliefs& out, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot open belief log";
    return false;
  }
  out = ObserverBeliefs{};
  out.file = path;
  std::string line;
  if (!std::getline(in, line)) {
    error = path + ": empty belief log";
    return false;
  }
  {
    Fields f(line);
    std::string_view magic, version, side, team;
    int unum = 0;
    if (!f.next(magic) || magic != "fullback-belief" || !f.next(version) || version != "1" || !f.next(side) ||
        (side != "l" && side != "r") || !f.integer(unum) || unum < 1 || unum > 11 || !f.next(team)) {
      error = path + ":1: not a belief log (expected 'fullback-belief 1 <l|r> <unum> <team>')";
      return false;
    }
    out.side = side[0];
    out.unum = unum;
    out.team = std::string(team);
  }
  std::vector<std::int32_t> row(ObserverBeliefs::kColumns);
  std::vector<ObserverBeliefs::Anonymous> anon;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    anon.clear();
    // A record the player was writing when it stopped has no newline: eof() tells it apart.
    if (in.eof() || !parse_record(line, row.data(), anon)) {
      ++out.skipped_lines;
      continue;
    }
    // The log keeps time order; a record out of order (a reconnect) is dropped.
    if (out.records > 0 && row[0] < out.values[static_cast<std::size_t>(out.records - 1) * ObserverBeliefs::kColumns]) {
      ++out.skipped_lines;
      continue;
    }
    out.values.insert(out.values.end(), row.begin(), row.end());
    out.anonymous_count.push_back(static_cast<std::int32_t>(anon.size()));
    out.anonymous.insert(out.anonymous.end(), anon.begin(), anon.end());
    ++out.records;
  }
  return true;
}

BeliefSet load_belief_dir(const std::string& dir) {
  BeliefSet set;
  std::error_code ec;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().extension() == ".belief") files.push_back(e.path());
  if (ec) {
    set.warnings.push_back(dir + ": cannot read the belief directory (" + ec.message() + ")");
    return set;
  }
  std::sort(files.begin(), files.end());
  for (const auto& p : files) {
    ObserverBeliefs o;
    std::string error;
    if (!load_belief_file(p.string(), o, error)) {
      set.warnings.push_back(error);
      continue;
    }
    if (o.skipped_lines > 0)
      set.warnings.push_back(p.string() + ": " + std::to_string(o.skipped_lines) + " unreadable line(s) skipped");
    const auto same = std::find_if(set.observers.begin(), set.observers.end(),
                                   [&](const ObserverBeliefs& x) { return x.slot() == o.slot(); });
    if (same != set.observers.end()) {
      set.warnings.push_back(p.string() + ": a second log for " + o.id() + " (kept " + same->file + ")");
      continue;
    }
    set.observers.push_back(std::move(o));
  }
  std::sort(set.observers.begin(), set.observers.end(),
            [](const ObserverBeliefs& a, const ObserverBeliefs& b) { return a.slot() < b.slot(); });
  if (set.observers.empty()) set.warnings.push_back(dir + ": no belief log (*.belief) found");
  return set;
}

std::vector<std::uint8_t> encode_observer(const ObserverBeliefs& o) {
  std::vector<std::uint8_t> out;
  encode_columns(o.values, o.records, ObserverBeliefs::kColumns, out);
  std::size_t k = 0;
  for (int r = 0; r < o.records; ++r) {
    const int n = o.anonymous_count[static_cast<std::size_t>(r)];
    encode_varint(n, out);
    for (int i = 0; i < n; ++i, ++k) {
      const auto& a = o.anonymous[k];
      encode_varint(a.side, out);
      encode_varint(a.x, out);
      encode_varint(a.y, out);
      encode_varint(a.count, out);
    }
  }
  return out;
}

}  // namespace fullback::replay
