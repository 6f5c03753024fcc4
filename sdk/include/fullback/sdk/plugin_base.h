#pragma once
// The root of every plugin interface, and the kinds the host knows.
#include <cstdint>
#include <string_view>

#include <fullback/sdk/export.h>

namespace fullback {

enum class PluginKind : std::uint32_t { Move = 1, Kick = 2, View = 3, Predictor = 4 };
FULLBACK_SDK_API std::string_view plugin_kind_name(PluginKind k);  ///< "move", "kick", ...

/// Common base of every plugin object (virtual destructor; the host deletes through it).
class FULLBACK_SDK_API Plugin {
 public:
  virtual ~Plugin();
};

}  // namespace fullback
