#include <fullback/sdk/behaviours.h>

namespace fullback {

// Out-of-line destructors give each interface one vtable and type_info, in the SDK library.
Plugin::~Plugin() = default;
MoveBehaviour::~MoveBehaviour() = default;
KickBehaviour::~KickBehaviour() = default;
ViewBehaviour::~ViewBehaviour() = default;
PluginContext::~PluginContext() = default;

std::string_view plugin_kind_name(PluginKind k) {
  switch (k) {
    case PluginKind::Move: return "move";
    case PluginKind::Kick: return "kick";
    case PluginKind::View: return "view";
    case PluginKind::Predictor: return "predictor";
  }
  return "unknown";
}

}  // namespace fullback
