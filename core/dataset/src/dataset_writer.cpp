#include <fullback/dataset/dataset_writer.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

#include <fullback/dataset/dataset_reader.h>
#include <fullback/sdk/features/extractor.h>
#include <fullback/sdk/features/schema.h>
#include <fullback/sdk/json_text.h>

namespace fullback::dataset {

namespace fs = std::filesystem;
using namespace fullback::features;

namespace {
std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Write to a temporary name, then rename: readers (and other players) never see half a file.
void write_atomically(const fs::path& p, const std::string& text) {
  const fs::path tmp = p.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out) throw std::runtime_error(tmp.string() + ": cannot write");
  }
  fs::rename(tmp, p);
}

}  // namespace

void ensure_schema_file(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir.string() + ": cannot create the dataset directory: " + ec.message());
  const fs::path file = dir / "schema.json";
  const std::string ours = dataset_schema().to_json();
  if (fs::exists(file)) {
    const std::string diff = schema_difference(read_text(file), ours);
    if (!diff.empty()) throw std::runtime_error(file.string() + ": another schema than this program's: " + diff);
    return;
  }
  write_atomically(file, ours);
}

DatasetWriter::DatasetWriter(WriterOptions options, std::ostream* log) : opt_(std::move(options)), log_(log) {
  if (opt_.flush_rows < 1) opt_.flush_rows = 1;
  ensure_schema_file(opt_.dir);
  rows_.assign(static_cast<std::size_t>(opt_.flush_rows) * kRowWidth, 0.0f);
  if (opt_.truth) truth_rows_.assign(static_cast<std::size_t>(opt_.flush_rows) * kFeatureCount, 0.0f);
  opponent_.reserve(32);
}

DatasetWriter::~DatasetWriter() { finish(); }

void DatasetWriter::fail(const std::string& why) noexcept {
  failed_ = true;
  if (!log_) return;
  try {
    *log_ << ("[dataset] " + why + "; this player writes no more rows\n") << std::flush;
  } catch (...) {
  }
}

bool DatasetWriter::open_files(const WorldState& wm) {
  opened_ = true;
  side_ = wm.self.side == Side::Right ? -1 : 1;
  unum_ = wm.self.unum;
  const std::string stem = opt_.team + "-m" + std::to_string(opt_.match) + "-" + (side_ < 0 ? "r" : "l") + "-" + std::to_string(unum_);
  // Never overwrite: a second run into the same directory gets a suffix.
  for (int k = 0; k < 100; ++k) {
    const std::string name = k == 0 ? stem : stem + "." + std::to_string(k);
    if (fs::exists(opt_.dir / (name + ".npy"))) continue;
    if (!main_.create(opt_.dir / (name + ".npy"), kRowWidth)) {
      if (fs::exists(opt_.dir / (name + ".npy"))) continue;  // lost a race for the name
      fail(main_.error());
      return false;
    }
    if (opt_.truth && !truth_.create(opt_.dir / (name + ".truth.npy"), kFeatureCount)) {
      fail(truth_.error());
      return false;
    }
    meta_path_ = opt_.dir / (name + ".meta.json");
    write_meta();
    return true;
  }
  fail("no free file name for " + stem + " in " + opt_.dir.string());
  return false;
}

void DatasetWriter::on_kick(const agent::DecisionInput& in, const WorldState& decided_on, const KickDecision& d) noexcept {
  if (failed_) return;
  if (!opened_ && !open_files(in.wm)) return;
  const WorldState& wm = in.wm;
  if (opponent_.empty() && !wm.their_team_name.empty()) opponent_.assign(wm.their_team_name.view());
  float* row = rows_.data() + static_cast<std::size_t>(buffered_) * kRowWidth;
  const ExtractInfo info = extract_features(WorldView(wm), std::span<float>(row + kRowFeatureBegin, kFeatureCount));
  row[kMetaMatch] = static_cast<float>(opt_.match);
  row[kMetaSide] = wm.self.side == Side::Right ? -1.0f : 1.0f;
  row[kMetaUnum] = static_cast<float>(wm.self.unum);
  row[kMetaCycle] = static_cast<float>(wm.time);
  row[kMetaPlayMode] = static_cast<float>(wm.play_mode);
  row[kMetaKickWorld] = decided_on.source == WorldSource::Fullstate ? 1.0f : 0.0f;
  row[kMetaOurScore] = static_cast<float>(wm.our_score);
  row[kMetaTheirScore] = static_cast<float>(wm.their_score);
  row[kMetaUnplaced] = static_cast<float>(info.unplaced);
  extract_labels(d, wm.self.unum, std::span<float>(row + kRowLabelBegin, kLabelCount));
  if (opt_.truth) {
    float* t = truth_rows_.data() + static_cast<std::size_t>(buffered_) * kFeatureCount;
    if (in.fwm) {
      extract_features(WorldView(*in.fwm), std::span<float>(t, kFeatureCount));
    } else {
      for (int i = 0; i < kFeatureCount; ++i) t[i] = std::numeric_limits<float>::quiet_NaN();
    }
  }
  if (++buffered_ >= opt_.flush_rows) flush();
}

void DatasetWriter::flush() noexcept {
  if (buffered_ == 0 || failed_) return;
  const auto n = static_cast<std::size_t>(buffered_);
  buffered_ = 0;
  // The truth file first: a kill in between leaves it one batch ahead, never behind, and the
  // reader keeps the rows both files hold.
  if (opt_.truth && !truth_.append(std::span<const float>(truth_rows_.data(), n * kFeatureCount))) {
    fail(truth_.error());
    return;
  }
  if (!main_.append(std::span<const float>(rows_.data(), n * kRowWidth))) {
    fail(main_.error());
    return;
  }
  write_meta();
}

void DatasetWriter::write_meta() noexcept {
  if (meta_path_.empty()) return;
  try {
    const std::string worlds = unum_ >= 1 && unum_ <= 11 ? opt_.slot_worlds[unum_] : std::string();
    std::string j = "{\"schema\": \"" + dataset_schema().hash_hex() + "\", \"team\": " + json_string(opt_.team) +
                    ", \"opponent\": " + json_string(opponent_) + ", \"match\": " + std::to_string(opt_.match) +
                    ", \"side\": " + std::to_string(side_) + ", \"unum\": " + std::to_string(unum_) +
                    ", \"rows\": " + std::to_string(main_.rows()) + ", \"truth\": " + (opt_.truth ? "true" : "false") +
                    ", \"slot_worlds\": " + json_string(worlds) + "}\n";
    write_atomically(meta_path_, j);
  } catch (const std::exception& e) {
    fail(std::string("meta file: ") + e.what());
  }
}

void DatasetWriter::finish() noexcept {
  flush();
  write_meta();
}

}  // namespace fullback::dataset
