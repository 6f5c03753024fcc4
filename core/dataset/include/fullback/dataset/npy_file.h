#pragma once
// A float32 matrix in NumPy's .npy format (version 1.0, C order), written a batch of rows at a
// time: the rows go first, then the header is rewritten with the new row count. The header has
// a fixed size, so a killed writer leaves a file numpy.load reads (the rows of the last
// completed batch); a torn last row is detected from the file size.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>

namespace fullback::dataset {

inline constexpr std::size_t kNpyHeaderBytes = 128;

/// The 128-byte header of a (rows, columns) '<f4' matrix.
std::string npy_header(std::int64_t rows, int columns);

class NpyWriter {
 public:
  NpyWriter() = default;
  NpyWriter(const NpyWriter&) = delete;
  NpyWriter& operator=(const NpyWriter&) = delete;
  ~NpyWriter();

  /// Creates the file (never overwrites: fails when it exists). False with error() on failure.
  bool create(const std::filesystem::path& file, int columns);
  /// Appends whole rows (size a multiple of columns), then rewrites the header. Allocates nothing.
  bool append(std::span<const float> rows);
  void close();
  bool is_open() const { return fd_ >= 0; }
  std::int64_t rows() const { return rows_; }
  const std::string& error() const { return error_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  int fd_ = -1;
  int columns_ = 0;
  std::int64_t rows_ = 0;
  std::filesystem::path path_;
  std::string error_;
};

struct NpyInfo {
  std::int64_t header_rows = 0;    ///< rows the header announces
  int columns = 0;
  std::size_t data_offset = 0;
  std::int64_t complete_rows = 0;  ///< whole rows in the file (may exceed header_rows after a kill)
  std::int64_t torn_bytes = 0;     ///< bytes of a partial last row (dropped)
};

/// Reads a .npy header written by NpyWriter (or numpy: '<f4', 2-D, C order). nullopt + error
/// on anything else.
std::optional<NpyInfo> read_npy_info(const std::filesystem::path& file, std::string& error);

}  // namespace fullback::dataset
