#pragma once
// Writes the kick-decision dataset of one player (docs/dataset.md): the plugin host shows it
// every kick its kick plugin decides; it turns the noisy world (WM) into the feature row, the
// decision into the labels, and appends the row to <dir>/<team>-m<match>-<l|r>-<unum>.npy
// (with truth: the same features on the fullstate world in a .truth.npy beside, row for row).
// Rows are buffered and written every flush_rows rows and when the player leaves; files are
// opened at the first row (the number is known then). Nothing is allocated per row once open.
#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include <fullback/dataset/npy_file.h>
#include <fullback/plugin_host/kick_observer.h>

namespace fullback::dataset {

struct WriterOptions {
  std::filesystem::path dir;
  bool truth = false;
  int flush_rows = 64;
  int match = 0;
  std::string team;            ///< our team name (file names)
  std::string slot_worlds[12]; ///< per shirt number: "move=noisy kick=fullstate view=noisy" (meta file)
};

/// Writes schema.json into `dir` (created when missing) unless an identical one is there.
/// Throws std::runtime_error when a different schema.json is there, naming the first difference.
void ensure_schema_file(const std::filesystem::path& dir);

class DatasetWriter final : public host::KickObserver {
 public:
  /// Throws std::runtime_error when the directory cannot be made or holds another schema.
  DatasetWriter(WriterOptions options, std::ostream* log);
  ~DatasetWriter() override;

  void on_kick(const agent::DecisionInput& in, const WorldState& decided_on, const KickDecision& d) noexcept override;
  void finish() noexcept override;

  std::int64_t rows_written() const { return main_.rows(); }
  int rows_buffered() const { return buffered_; }
  const std::filesystem::path& file() const { return main_.path(); }

 private:
  bool open_files(const WorldState& wm);
  void flush() noexcept;
  void write_meta() noexcept;
  void fail(const std::string& why) noexcept;

  WriterOptions opt_;
  std::ostream* log_;
  NpyWriter main_, truth_;
  std::vector<float> rows_, truth_rows_;
  int buffered_ = 0;
  bool opened_ = false;
  bool failed_ = false;
  int side_ = 0, unum_ = 0;
  std::string opponent_;
  std::filesystem::path meta_path_;
};

}  // namespace fullback::dataset
