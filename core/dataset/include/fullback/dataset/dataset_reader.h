#pragma once
// Reads a dataset directory (schema.json + the players' .npy files) for fullback-dataset info
// and export-csv, and for tests. A directory whose schema.json differs from this program's
// schema is refused, naming the first differing field. Torn last rows are dropped and counted.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fullback::dataset {

/// "" when the two schema.json texts are the same; else what differs first ("column 57
/// 'tm2.x': file has ..., this program has ..." or "field 'hash': ...").
std::string schema_difference(std::string_view file_json, std::string_view program_json);

struct DatasetFile {
  std::filesystem::path path;        ///< the .npy of rows
  std::filesystem::path truth;       ///< its .truth.npy, empty when there is none
  std::int64_t rows = 0;             ///< complete rows used (those the truth file holds too)
  std::int64_t header_rows = 0;
  std::int64_t torn_bytes = 0;       ///< partial last row, dropped
  std::size_t data_offset = 0;       ///< where the rows start
  std::string team, opponent;        ///< from the .meta.json beside (empty when missing)
};

class DatasetDir {
 public:
  /// Throws std::runtime_error: no schema.json, another schema, an unreadable .npy file.
  explicit DatasetDir(std::filesystem::path dir);
  const std::filesystem::path& dir() const { return dir_; }
  const std::vector<DatasetFile>& files() const { return files_; }
  std::int64_t rows() const;
  std::int64_t torn_rows() const;    ///< files that ended in a partial row
  /// Calls fn(file, row) for every complete row (the schema's width), file by file, at most
  /// `limit` rows (< 0: all). Returns the rows visited.
  std::int64_t for_each_row(const std::function<void(const DatasetFile&, std::span<const float>)>& fn,
                            std::int64_t limit = -1) const;

 private:
  std::filesystem::path dir_;
  std::vector<DatasetFile> files_;
};

}  // namespace fullback::dataset
