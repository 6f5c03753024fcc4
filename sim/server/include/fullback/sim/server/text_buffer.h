#pragma once
// Append-only text buffer for building server messages without allocating once warm:
// the storage grows to the largest message and is then reused (clear() keeps capacity).
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>

namespace fullback::sim::server {

class TextBuffer {
 public:
  TextBuffer() { buf_.reserve(4096); }
  void clear() { buf_.clear(); }
  std::string_view view() const { return buf_; }
  const char* data() const { return buf_.data(); }
  std::size_t size() const { return buf_.size(); }
  const std::string& str() const { return buf_; }

  TextBuffer& put(std::string_view s) { buf_.append(s); return *this; }
  TextBuffer& put(char c) { buf_.push_back(c); return *this; }
  TextBuffer& put_int(long long v) {
    char tmp[24];
    auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
    buf_.append(tmp, r.ptr);
    return *this;
  }
  /// A double as an iostream with default settings prints it (6 significant digits, %g).
  TextBuffer& put_num(double v) {
    char tmp[32];
    auto r = std::to_chars(tmp, tmp + sizeof tmp, v, std::chars_format::general, 6);
    if (r.ec != std::errc{}) return put("0");
    // to_chars "general" matches %g except for infinities/NaN spelled "inf"/"nan" (also %g).
    buf_.append(tmp, r.ptr);
    return *this;
  }
  /// Appends the terminating NUL every server datagram carries.
  TextBuffer& put_nul() { buf_.push_back('\0'); return *this; }

 private:
  std::string buf_;
};

}  // namespace fullback::sim::server
