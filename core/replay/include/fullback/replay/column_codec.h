#pragma once
// The compact encoding of a replay's numbers: integer columns, each delta-coded over time as
// zigzag varints (a column that changes little costs about a byte a value), the whole buffer
// deflated (zlib format, what the browser's DecompressionStream("deflate") reads) and base64'd
// into the page. The page's JavaScript decoder mirrors decode_columns.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace fullback::replay {

/// Appends `rows` x `columns` values (row-major: values[row * columns + col]) column by column.
void encode_columns(const std::vector<std::int32_t>& values, int rows, int columns, std::vector<std::uint8_t>& out);
/// Appends one zigzag varint (for list-shaped data after the columns).
void encode_varint(std::int64_t v, std::vector<std::uint8_t>& out);

/// The inverse of encode_columns, starting at `pos` (advanced past the columns). False on a
/// truncated or malformed buffer.
bool decode_columns(const std::vector<std::uint8_t>& in, std::size_t& pos, int rows, int columns,
                    std::vector<std::int32_t>& values);
bool decode_varint(const std::vector<std::uint8_t>& in, std::size_t& pos, std::int64_t& v);

/// zlib deflate / inflate; inflate returns false on corrupt input.
std::vector<std::uint8_t> deflate_bytes(const std::vector<std::uint8_t>& in);
bool inflate_bytes(const std::vector<std::uint8_t>& in, std::vector<std::uint8_t>& out);

std::string base64_encode(const std::vector<std::uint8_t>& in);
bool base64_decode(std::string_view in, std::vector<std::uint8_t>& out);

}  // namespace fullback::replay
