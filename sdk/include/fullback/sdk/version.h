#pragma once
// Semantic version of the SDK ABI. Before 1.0 a plugin must match major.minor exactly.
#define FULLBACK_SDK_VERSION_MAJOR 0
#define FULLBACK_SDK_VERSION_MINOR 1
#define FULLBACK_SDK_VERSION_PATCH 0

#include <cstdint>

namespace fullback {
struct SdkVersion {
  std::uint16_t major = FULLBACK_SDK_VERSION_MAJOR;
  std::uint16_t minor = FULLBACK_SDK_VERSION_MINOR;
  std::uint16_t patch = FULLBACK_SDK_VERSION_PATCH;
};
inline constexpr SdkVersion kSdkVersion{};
}  // namespace fullback
