#include <fullback/dataset/dataset_reader.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fullback/dataset/npy_file.h>
#include <fullback/sdk/features/schema.h>

namespace fullback::dataset {

namespace fs = std::filesystem;

namespace {

std::vector<std::string_view> lines_of(std::string_view s) {
  std::vector<std::string_view> out;
  while (!s.empty()) {
    const auto e = s.find('\n');
    out.push_back(s.substr(0, e));
    if (e == std::string_view::npos) break;
    s.remove_prefix(e + 1);
  }
  return out;
}

std::string trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == ',')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == ',' || s.back() == '\r')) s.remove_suffix(1);
  return std::string(s);
}

// The value of "key": "..." in a one-line JSON object (the meta file), "" when absent.
std::string json_string(std::string_view text, std::string_view key) {
  std::string k;  // built by appends: GCC 12's -Wrestrict misfires on "literal" + std::string
  k.reserve(key.size() + 4);
  k.append("\"").append(key).append("\": \"");
  const auto b = text.find(k);
  if (b == std::string_view::npos) return {};
  std::string out;
  for (std::size_t i = b + k.size(); i < text.size() && text[i] != '"'; ++i) {
    if (text[i] == '\\' && i + 1 < text.size()) ++i;
    out += text[i];
  }
  return out;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::string schema_difference(std::string_view file_json, std::string_view program_json) {
  const auto a = lines_of(file_json), b = lines_of(program_json);
  const std::size_t n = std::max(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    const std::string x = i < a.size() ? trimmed(a[i]) : std::string("(end of file)");
    const std::string y = i < b.size() ? trimmed(b[i]) : std::string("(end)");
    if (x == y) continue;
    // Name the field: a column line names its column, a top-level line its key.
    std::string field = json_string(y, "name");
    if (!field.empty()) return "column '" + field + "': file has " + x + "; this program has " + y;
    const auto q = y.find('"');
    const auto q2 = q == std::string::npos ? q : y.find('"', q + 1);
    field = q2 == std::string::npos ? std::string("line ") + std::to_string(i + 1) : y.substr(q + 1, q2 - q - 1);
    return "field '" + field + "': file has " + x + "; this program has " + y;
  }
  return {};
}

DatasetDir::DatasetDir(fs::path dir) : dir_(std::move(dir)) {
  const fs::path schema = dir_ / "schema.json";
  if (!fs::exists(schema)) throw std::runtime_error(schema.string() + ": missing (not a fullback dataset directory?)");
  const std::string diff = schema_difference(read_text(schema), features::dataset_schema().to_json());
  if (!diff.empty()) throw std::runtime_error(schema.string() + ": differs from this program's schema: " + diff);
  std::vector<fs::path> paths;
  for (const auto& e : fs::directory_iterator(dir_)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && name.size() > 4 && name.ends_with(".npy") && !name.ends_with(".truth.npy"))
      paths.push_back(e.path());
  }
  std::sort(paths.begin(), paths.end());
  for (const fs::path& p : paths) {
    std::string err;
    const auto info = read_npy_info(p, err);
    if (!info) throw std::runtime_error(err);
    if (info->columns != features::kRowWidth)
      throw std::runtime_error(p.string() + ": " + std::to_string(info->columns) + " columns, the schema has " +
                               std::to_string(features::kRowWidth));
    DatasetFile f;
    f.path = p;
    f.rows = info->complete_rows;
    f.header_rows = info->header_rows;
    f.torn_bytes = info->torn_bytes;
    f.data_offset = info->data_offset;
    const std::string stem = p.string().substr(0, p.string().size() - 4);
    const fs::path truth = stem + ".truth.npy";
    if (fs::exists(truth)) {
      const auto t = read_npy_info(truth, err);
      if (!t) throw std::runtime_error(err);
      if (t->columns != features::kFeatureCount)
        throw std::runtime_error(truth.string() + ": " + std::to_string(t->columns) + " columns, the schema's features are " +
                                 std::to_string(features::kFeatureCount));
      f.truth = truth;
      f.rows = std::min(f.rows, t->complete_rows);
    }
    const fs::path meta = stem + ".meta.json";
    if (fs::exists(meta)) {
      const std::string m = read_text(meta);
      f.team = json_string(m, "team");
      f.opponent = json_string(m, "opponent");
    }
    files_.push_back(std::move(f));
  }
}

std::int64_t DatasetDir::rows() const {
  std::int64_t n = 0;
  for (const auto& f : files_) n += f.rows;
  return n;
}

std::int64_t DatasetDir::torn_rows() const {
  std::int64_t n = 0;
  for (const auto& f : files_) n += f.torn_bytes > 0 ? 1 : 0;
  return n;
}

std::int64_t DatasetDir::for_each_row(const std::function<void(const DatasetFile&, std::span<const float>)>& fn,
                                      std::int64_t limit) const {
  constexpr std::int64_t kBlock = 4096;
  const std::size_t width = features::kRowWidth;
  std::vector<float> buf;
  std::int64_t done = 0;
  for (const auto& f : files_) {
    std::ifstream in(f.path, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(f.data_offset));
    for (std::int64_t r = 0; r < f.rows; r += kBlock) {
      std::int64_t n = std::min(kBlock, f.rows - r);
      if (limit >= 0) n = std::min(n, limit - done);
      if (n <= 0) return done;
      buf.resize(static_cast<std::size_t>(n) * width);
      if (!in.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(buf.size() * sizeof(float))))
        throw std::runtime_error(f.path.string() + ": read failed");
      for (std::int64_t i = 0; i < n; ++i) fn(f, std::span<const float>(buf.data() + i * width, width));
      done += n;
    }
  }
  return done;
}

}  // namespace fullback::dataset
