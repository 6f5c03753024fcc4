#include <fullback/dataset/npy_file.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

namespace fullback::dataset {

std::string npy_header(std::int64_t rows, int columns) {
  std::string dict = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + std::to_string(rows) + ", " +
                     std::to_string(columns) + "), }";
  std::string h = std::string("\x93NUMPY\x01\x00", 8);
  const std::size_t len = kNpyHeaderBytes - 10;
  h += static_cast<char>(len & 0xff);
  h += static_cast<char>((len >> 8) & 0xff);
  dict.resize(len - 1, ' ');
  h += dict;
  h += '\n';
  return h;
}

NpyWriter::~NpyWriter() { close(); }

namespace {
bool write_all(int fd, const char* p, std::size_t n, off_t at) {
  while (n > 0) {
    const ssize_t k = ::pwrite(fd, p, n, at);
    if (k < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += k;
    n -= static_cast<std::size_t>(k);
    at += k;
  }
  return true;
}
}  // namespace

bool NpyWriter::create(const std::filesystem::path& file, int columns) {
  close();
  path_ = file;
  columns_ = columns;
  rows_ = 0;
  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    error_ = file.string() + ": " + std::strerror(errno);
    return false;
  }
  const std::string h = npy_header(0, columns);
  if (!write_all(fd_, h.data(), h.size(), 0)) {
    error_ = file.string() + ": " + std::strerror(errno);
    close();
    return false;
  }
  return true;
}

bool NpyWriter::append(std::span<const float> rows) {
  if (fd_ < 0 || columns_ <= 0) return false;
  const std::int64_t n = static_cast<std::int64_t>(rows.size()) / columns_;
  const off_t at = static_cast<off_t>(kNpyHeaderBytes + static_cast<std::size_t>(rows_) * columns_ * sizeof(float));
  if (!write_all(fd_, reinterpret_cast<const char*>(rows.data()), static_cast<std::size_t>(n) * columns_ * sizeof(float), at)) {
    error_ = path_.string() + ": " + std::strerror(errno);
    return false;
  }
  rows_ += n;
  // The header is built in a fixed buffer: no allocation per flush.
  char header[kNpyHeaderBytes];
  std::memset(header, ' ', sizeof header);
  std::memcpy(header, "\x93NUMPY\x01\x00", 8);
  header[8] = static_cast<char>((kNpyHeaderBytes - 10) & 0xff);
  header[9] = 0;
  const int len = std::snprintf(header + 10, kNpyHeaderBytes - 10, "{'descr': '<f4', 'fortran_order': False, 'shape': (%lld, %d), }",
                                static_cast<long long>(rows_), columns_);
  header[10 + len] = ' ';  // snprintf's terminator
  header[kNpyHeaderBytes - 1] = '\n';
  if (!write_all(fd_, header, sizeof header, 0)) {
    error_ = path_.string() + ": " + std::strerror(errno);
    return false;
  }
  return true;
}

void NpyWriter::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

std::optional<NpyInfo> read_npy_info(const std::filesystem::path& file, std::string& error) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    error = file.string() + ": cannot open";
    return std::nullopt;
  }
  char pre[10];
  if (!in.read(pre, 10) || std::memcmp(pre, "\x93NUMPY", 6) != 0) {
    error = file.string() + ": not a .npy file";
    return std::nullopt;
  }
  if (pre[6] != 1) {
    error = file.string() + ": .npy version " + std::to_string(static_cast<int>(pre[6])) + " (expected 1)";
    return std::nullopt;
  }
  const std::size_t len = static_cast<unsigned char>(pre[8]) | (static_cast<std::size_t>(static_cast<unsigned char>(pre[9])) << 8);
  std::string dict(len, '\0');
  if (!in.read(dict.data(), static_cast<std::streamsize>(len))) {
    error = file.string() + ": truncated .npy header";
    return std::nullopt;
  }
  if (dict.find("'descr': '<f4'") == std::string::npos || dict.find("'fortran_order': False") == std::string::npos) {
    error = file.string() + ": expected a little-endian float32 C-order matrix";
    return std::nullopt;
  }
  const auto s = dict.find("'shape': (");
  long long rows = -1, cols = -1;
  if (s == std::string::npos || std::sscanf(dict.c_str() + s, "'shape': (%lld, %lld)", &rows, &cols) != 2 || rows < 0 || cols <= 0) {
    error = file.string() + ": expected a 2-D shape in the .npy header";
    return std::nullopt;
  }
  NpyInfo info;
  info.header_rows = rows;
  info.columns = static_cast<int>(cols);
  info.data_offset = 10 + len;
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  const std::size_t data = size > info.data_offset ? size - info.data_offset : 0;
  const std::size_t row_bytes = static_cast<std::size_t>(cols) * sizeof(float);
  info.complete_rows = static_cast<std::int64_t>(data / row_bytes);
  info.torn_bytes = static_cast<std::int64_t>(data % row_bytes);
  return info;
}

}  // namespace fullback::dataset
