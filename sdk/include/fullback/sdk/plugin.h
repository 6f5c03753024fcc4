#pragma once
// What makes a .so a Fullback plugin: one exported extern "C" function, fullback_plugin_v1,
// returning a constant PluginDescriptor. Write it with FULLBACK_PLUGIN(kind, "name", Class) in
// exactly one source file of the plugin, never by hand:
//
//   class Chain : public fullback::KickBehaviour {
//    public:
//     static constexpr std::array kParams{fullback::ParamSpec{"depth", "int", "2", "search depth"}};
//     Chain(const fullback::PluginContext&, const fullback::Params& p) : depth_(p.get<int>("depth", {.min = 1, .fallback = 2})) {}
//     fullback::KickDecision decide(const fullback::WorldView&, fullback::Actions&) override;
//   };
//   FULLBACK_PLUGIN(kick, "chain", Chain)
//
// The host checks size, SDK version, build tag and kind, in that order, before it calls create.
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <type_traits>

#include <fullback/sdk/behaviours.h>
#include <fullback/sdk/plugin_params.h>
#include <fullback/sdk/version.h>

namespace fullback {

/// One documented parameter (for `fullback-plugin info` and the README; reads use Params).
struct ParamSpec {
  const char* name;
  const char* type;          ///< "double", "int", "bool", "string", "path", "double[]"
  const char* default_text;  ///< "" when required
  const char* doc;
};

using PluginCreateFn = std::unique_ptr<Plugin> (*)(const PluginContext&, const Params&);

/// Layout v1 (the _v1 in the symbol name). Plain data; `size` is read first.
struct PluginDescriptor {
  std::uint32_t size;
  std::uint16_t sdk_major;
  std::uint16_t sdk_minor;
  std::uint16_t sdk_patch;
  std::uint16_t reserved;
  const char* build_tag;
  PluginKind kind;
  const char* name;
  const ParamSpec* params;
  std::uint32_t param_count;
  PluginCreateFn create;
};

inline constexpr const char* kPluginSymbol = "fullback_plugin_v1";
using PluginEntryFn = const PluginDescriptor* (*)();

/// The interface type for each kind token of FULLBACK_PLUGIN.
namespace plugin_kinds {
using move = MoveBehaviour;
using kick = KickBehaviour;
using view = ViewBehaviour;
using predictor = Predictor;
}  // namespace plugin_kinds

namespace detail {
template <class C>
constexpr const ParamSpec* param_specs_data() {
  if constexpr (requires { C::kParams.data(); }) return C::kParams.data(); else return nullptr;
}
template <class C>
constexpr std::uint32_t param_specs_count() {
  if constexpr (requires { C::kParams.size(); }) return static_cast<std::uint32_t>(C::kParams.size()); else return 0;
}
}  // namespace detail

}  // namespace fullback

#define FULLBACK_DETAIL_STR2(x) #x
#define FULLBACK_DETAIL_STR(x) FULLBACK_DETAIL_STR2(x)
#define FULLBACK_DETAIL_CAT2(a, b) a##b
#define FULLBACK_DETAIL_CAT(a, b) FULLBACK_DETAIL_CAT2(a, b)

// The build tag: what must match between host and plugin beyond the SDK version.
#if defined(__clang__)
#define FULLBACK_DETAIL_COMPILER "clang-" FULLBACK_DETAIL_STR(__clang_major__)
#elif defined(__GNUC__)
#define FULLBACK_DETAIL_COMPILER "gcc-" FULLBACK_DETAIL_STR(__GNUC__)
#else
#define FULLBACK_DETAIL_COMPILER "unknown-compiler"
#endif
#if defined(_GLIBCXX_USE_CXX11_ABI)
#define FULLBACK_DETAIL_CXXABI " cxx11abi=" FULLBACK_DETAIL_STR(_GLIBCXX_USE_CXX11_ABI)
#else
#define FULLBACK_DETAIL_CXXABI " cxx11abi=?"
#endif
#if defined(__GXX_RTTI) || defined(__cpp_rtti)
#define FULLBACK_DETAIL_RTTI " rtti"
#else
#define FULLBACK_DETAIL_RTTI " no-rtti"
#endif
#if defined(__cpp_exceptions)
#define FULLBACK_DETAIL_EXC " exceptions"
#else
#define FULLBACK_DETAIL_EXC " no-exceptions"
#endif
#if defined(__AVX__)
#define FULLBACK_DETAIL_ALIGN " avx"
#else
#define FULLBACK_DETAIL_ALIGN " sse"
#endif
#define FULLBACK_BUILD_TAG FULLBACK_DETAIL_COMPILER FULLBACK_DETAIL_CXXABI FULLBACK_DETAIL_RTTI FULLBACK_DETAIL_EXC FULLBACK_DETAIL_ALIGN

/// In a test that links a plugin's object library: declares its descriptor accessor,
/// fullback_plugin_descriptor_<kind>_<name>().
#define FULLBACK_DECLARE_PLUGIN(kind, name) \
  const ::fullback::PluginDescriptor& fullback_plugin_descriptor_##kind##_##name()

#if defined(FULLBACK_PLUGIN_ID)
// Built by fullback_add_plugin(): the accessor has a per-plugin name, and the exported symbol
// is generated into the MODULE only, so several plugins can be linked into one test.
#define FULLBACK_DETAIL_PLUGIN_EXPORT \
  const ::fullback::PluginDescriptor& FULLBACK_DETAIL_CAT(fullback_plugin_descriptor_, FULLBACK_PLUGIN_ID)() { \
    return fullback_detail_plugin::kDescriptor; \
  }
#else
// Built by hand: export the entry point right here.
#define FULLBACK_DETAIL_PLUGIN_EXPORT \
  extern "C" __attribute__((visibility("default"))) const ::fullback::PluginDescriptor* fullback_plugin_v1() { \
    return &fullback_detail_plugin::kDescriptor; \
  }
#endif

#if defined(FULLBACK_PLUGIN_NAME) && defined(FULLBACK_PLUGIN_KIND)
#define FULLBACK_DETAIL_PLUGIN_CHECK_NAME(kind, name) \
  static_assert(::std::string_view(name) == FULLBACK_PLUGIN_NAME, \
                "FULLBACK_PLUGIN name differs from the name given to fullback_add_plugin()"); \
  static_assert(::std::string_view(#kind) == FULLBACK_PLUGIN_KIND, \
                "FULLBACK_PLUGIN kind differs from the KIND given to fullback_add_plugin()");
#else
#define FULLBACK_DETAIL_PLUGIN_CHECK_NAME(kind, name)
#endif

// Use at global scope, once per plugin. Everything but the entry point has internal linkage.
#define FULLBACK_PLUGIN(kind, name, Class)                                                             \
  namespace {                                                                                          \
  namespace fullback_detail_plugin {                                                                   \
  using Interface = ::fullback::plugin_kinds::kind;                                                    \
  static_assert(::std::is_base_of_v<Interface, Class>,                                                 \
                "FULLBACK_PLUGIN: " #Class " does not implement the " #kind " interface");            \
  static_assert(!::std::is_abstract_v<Class>, "FULLBACK_PLUGIN: " #Class " leaves pure virtuals");   \
  static_assert(::std::is_constructible_v<Class, const ::fullback::PluginContext&, const ::fullback::Params&>, \
                "FULLBACK_PLUGIN: " #Class " needs a constructor (const PluginContext&, const Params&)"); \
  FULLBACK_DETAIL_PLUGIN_CHECK_NAME(kind, name)                                                        \
  ::std::unique_ptr<::fullback::Plugin> create(const ::fullback::PluginContext& ctx,            \
                                                      const ::fullback::Params& params) {              \
    return ::std::make_unique<Class>(ctx, params);                                                     \
  }                                                                                                    \
  constexpr ::fullback::PluginDescriptor kDescriptor{                                           \
      sizeof(::fullback::PluginDescriptor), FULLBACK_SDK_VERSION_MAJOR, FULLBACK_SDK_VERSION_MINOR,    \
      FULLBACK_SDK_VERSION_PATCH, 0, FULLBACK_BUILD_TAG, Interface::kKind, name,                       \
      ::fullback::detail::param_specs_data<Class>(), ::fullback::detail::param_specs_count<Class>(),  \
      &create};                                                                                        \
  }                                                                                                    \
  }                                                                                                    \
  FULLBACK_DETAIL_PLUGIN_EXPORT
