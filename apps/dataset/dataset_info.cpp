#include "dataset_info.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <fullback/sdk/features/schema.h>
#include <fullback/sdk/kick_decision.h>
#include <fullback/sdk/types.h>

namespace fullback::dataset {

using namespace fullback::features;

void print_info(const DatasetDir& d, std::ostream& out) {
  const Schema& schema = dataset_schema();
  const auto& cols = schema.columns();
  std::map<int, std::int64_t> category, description, kick_world, play_on;
  std::set<std::pair<std::string, int>> matches;  // (team pair, match number)
  // Per mask feature name ("m_type" over all opponent slots, ...): rows known / rows counted.
  struct Rate { std::int64_t missing = 0, total = 0; };
  std::map<std::string, Rate> mask_rates;
  std::int64_t nan_without_mask = 0, nan_labels = 0;
  std::vector<int> mask_cols;
  for (int i = 0; i < schema.width(); ++i)
    if (cols[static_cast<std::size_t>(i)].kind == ColumnKind::Mask) mask_cols.push_back(i);
  const std::int64_t n = d.for_each_row([&](const DatasetFile& f, std::span<const float> r) {
    ++category[static_cast<int>(r[kRowLabelBegin + kLabelCategory])];
    ++description[static_cast<int>(r[kRowLabelBegin + kLabelDescription])];
    ++kick_world[static_cast<int>(r[kMetaKickWorld])];
    ++play_on[r[kMetaPlayMode] == static_cast<float>(PlayMode::PlayOn) ? 1 : 0];
    const std::string pair = f.team < f.opponent ? f.team + "|" + f.opponent : f.opponent + "|" + f.team;
    matches.insert({pair, static_cast<int>(r[kMetaMatch])});
    for (int c : mask_cols) {
      const Column& col = cols[static_cast<std::size_t>(c)];
      // A player mask counts among present players only (m_present itself over all slots).
      if (col.team >= 0 && col.feature != "m_present") {
        const int present = column(col.team == 0 ? Team::Ours : Team::Theirs, col.slot, kMaskPresent);
        if (r[static_cast<std::size_t>(kRowFeatureBegin + present)] < 0.5f) continue;
      }
      Rate& rate = mask_rates[(col.team < 0 ? std::string() : col.team == 0 ? "tm." : "op.") + col.feature];
      ++rate.total;
      if (r[static_cast<std::size_t>(c)] < 0.5f) ++rate.missing;
    }
    for (int c = 0; c < schema.width(); ++c) {
      if (!std::isnan(r[static_cast<std::size_t>(c)])) continue;
      const Column& col = cols[static_cast<std::size_t>(c)];
      if (col.section == Section::Label) ++nan_labels;
      else if (col.mask < 0 || r[static_cast<std::size_t>(col.mask)] > 0.5f) ++nan_without_mask;
    }
  });
  char line[256];
  auto pct = [&](std::int64_t k, std::int64_t t) { return t > 0 ? 100.0 * static_cast<double>(k) / static_cast<double>(t) : 0.0; };
  out << "directory: " << d.dir().string() << "\n";
  out << "schema:    " << schema.hash_hex() << " (" << schema.width() << " columns: " << kMetaCount << " meta, "
      << kFeatureCount << " features, " << kLabelCount << " labels)\n";
  out << "rows:      " << n << " in " << d.files().size() << " files, " << matches.size() << " matches\n";
  std::int64_t torn = 0, unannounced = 0;
  for (const auto& f : d.files()) {
    torn += f.torn_bytes > 0 ? 1 : 0;
    unannounced += f.rows > f.header_rows ? f.rows - f.header_rows : 0;
  }
  out << "torn rows dropped: " << torn << "; rows beyond the header count (a killed writer's last batch): " << unannounced << "\n";
  out << "NaN where the mask says known: " << nan_without_mask << "; NaN labels: " << nan_labels << "\n";
  out << "\ncategory:\n";
  for (const auto& [k, c] : category) {
    std::snprintf(line, sizeof line, "  %-14s %10lld  %5.1f%%\n", std::string(kick_category_name(static_cast<KickCategory>(k))).c_str(),
                  static_cast<long long>(c), pct(c, n));
    out << line;
  }
  out << "description:\n";
  for (const auto& [k, c] : description) {
    std::snprintf(line, sizeof line, "  %-14s %10lld  %5.1f%%\n",
                  std::string(kick_description_name(static_cast<KickDescription>(k))).c_str(), static_cast<long long>(c), pct(c, n));
    out << line;
  }
  out << "kick slot world:\n";
  for (const auto& [k, c] : kick_world) {
    std::snprintf(line, sizeof line, "  %-14s %10lld  %5.1f%%\n", k == 1 ? "fullstate" : "noisy", static_cast<long long>(c), pct(c, n));
    out << line;
  }
  std::snprintf(line, sizeof line, "play mode:\n  %-14s %10lld  %5.1f%%\n  %-14s %10lld  %5.1f%%\n", "play_on",
                static_cast<long long>(play_on[1]), pct(play_on[1], n), "set plays", static_cast<long long>(play_on[0]),
                pct(play_on[0], n));
  out << line;
  out << "missing rates (player masks: among present players; m_present: over all slots):\n";
  for (const auto& [name, rate] : mask_rates) {
    std::snprintf(line, sizeof line, "  %-16s %5.1f%% missing\n", name.c_str(), pct(rate.missing, rate.total));
    out << line;
  }
}

std::int64_t export_csv(const DatasetDir& d, std::ostream& out, std::int64_t max_rows) {
  const auto& cols = dataset_schema().columns();
  out << "opponent";
  for (const Column& c : cols) out << ',' << c.name;
  out << '\n';
  char buf[32];
  return d.for_each_row(
      [&](const DatasetFile& f, std::span<const float> r) {
        out << f.opponent;
        for (float v : r) {
          if (std::isnan(v)) out << ",nan";
          else {
            std::snprintf(buf, sizeof buf, ",%.9g", static_cast<double>(v));
            out << buf;
          }
        }
        out << '\n';
      },
      max_rows);
}

}  // namespace fullback::dataset
