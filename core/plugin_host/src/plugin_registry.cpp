// The only file that touches Boost.DLL (BOOST_DLL_USE_STD_FS is a target compile definition).
#include <fullback/plugin_host/plugin_registry.h>

#include <dlfcn.h>

#include <cstdlib>
#include <cstring>
#include <system_error>
#include <vector>  // boost/dll with std::filesystem needs <vector> first

#include <boost/dll/shared_library.hpp>

namespace fullback::host {

namespace fs = std::filesystem;

std::vector<std::string> PluginInfo::param_names() const {
  std::vector<std::string> out;
  for (const auto& p : params) out.push_back(p.name);
  return out;
}

std::string_view host_build_tag() { return FULLBACK_BUILD_TAG; }

namespace {

std::string version_str(unsigned a, unsigned b, unsigned c) {
  return std::to_string(a) + "." + std::to_string(b) + "." + std::to_string(c);
}

// Boost wraps dlerror as "...load() failed (dlerror system message: <text>): <errc text>";
// the dlerror text is the useful part.
std::string dlerror_part(const std::string& what) {
  const std::string key = "dlerror system message: ";
  const auto b = what.find(key);
  if (b == std::string::npos) return what;
  const auto e = what.rfind("): ");
  const auto start = b + key.size();
  return what.substr(start, e != std::string::npos && e > start ? e - start : std::string::npos);
}

bool looks_like_path(std::string_view s) {
  return s.find('/') != std::string_view::npos || (s.size() > 3 && s.substr(s.size() - 3) == ".so");
}

void append_unique(std::vector<fs::path>& dirs, const fs::path& d) {
  if (d.empty()) return;
  for (const auto& x : dirs)
    if (x == d) return;
  dirs.push_back(d);
}

}  // namespace

PluginRegistry::PluginRegistry(Options opt) : unload_(opt.unload) {
  for (const auto& d : opt.search_dirs) append_unique(dirs_, d);
  if (!opt.add_default_dirs) return;
  if (const char* env = std::getenv("FULLBACK_PLUGIN_PATH")) {
    std::string_view rest(env);
    while (!rest.empty()) {
      const auto colon = rest.find(':');
      append_unique(dirs_, fs::path(std::string(rest.substr(0, colon))));
      if (colon == std::string_view::npos) break;
      rest.remove_prefix(colon + 1);
    }
  }
#ifdef FULLBACK_BUILD_PLUGIN_DIR
  append_unique(dirs_, FULLBACK_BUILD_PLUGIN_DIR);
#endif
#ifdef FULLBACK_INSTALL_PLUGIN_DIR
  append_unique(dirs_, FULLBACK_INSTALL_PLUGIN_DIR);
#endif
}

std::string PluginRegistry::file_name(PluginKind kind, std::string_view name) {
  return "fullback-" + std::string(plugin_kind_name(kind)) + "-" + std::string(name) + ".so";
}

std::shared_ptr<const LoadedLibrary> PluginRegistry::load(PluginKind kind, std::string_view name_or_path) {
  if (looks_like_path(name_or_path)) return load_file(fs::path(std::string(name_or_path)), kind);
  const std::string file = file_name(kind, name_or_path);
  std::string searched;
  for (const auto& d : dirs_) {
    std::error_code ec;
    if (fs::is_regular_file(d / file, ec)) {
      auto lib = load_file(d / file, kind);
      if (lib->info().name != name_or_path)
        throw PluginLoadError((d / file).string(), LoadStage::WrongKind,
                              "declares the name '" + lib->info().name + "', expected '" + std::string(name_or_path) + "'");
      return lib;
    }
    searched += (searched.empty() ? "" : ", ") + d.string();
  }
  throw PluginLoadError(file, LoadStage::NotFound,
                        "no " + std::string(plugin_kind_name(kind)) + " plugin '" + std::string(name_or_path) +
                            "' (searched: " + (searched.empty() ? "no directories configured" : searched) + ")");
}

std::shared_ptr<const LoadedLibrary> PluginRegistry::load_file(const fs::path& file, std::optional<PluginKind> expected) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw PluginLoadError(file.string(), LoadStage::NotFound, "no such file: " + file.string());
  const fs::path canon = fs::canonical(file, ec);
  const std::string key = ec ? fs::absolute(file).string() : canon.string();

  std::shared_ptr<const LoadedLibrary> lib;
  if (auto it = cache_.find(key); it != cache_.end()) lib = it->second.lock();
  if (!lib) {
    // rtld_now: an unresolved symbol fails here, not mid-match. RTLD_LOCAL keeps plugins apart.
    int flags = RTLD_NOW | RTLD_LOCAL;
    if (!unload_) flags |= RTLD_NODELETE;
    auto dl = std::make_shared<boost::dll::shared_library>();
    try {
      dl->load(fs::path(key), static_cast<boost::dll::load_mode::type>(flags));
    } catch (const std::exception& e) {
      throw PluginLoadError(key, LoadStage::NotLoadable, "cannot load: " + dlerror_part(e.what()));
    }
    if (!dl->has(kPluginSymbol))
      throw PluginLoadError(key, LoadStage::NotAPlugin,
                            std::string("not a Fullback plugin: it exports no '") + kPluginSymbol +
                                "' symbol (was it built with FULLBACK_PLUGIN / fullback_add_plugin?)");
    const PluginEntryFn entry = dl->get<const PluginDescriptor*()>(kPluginSymbol);
    const PluginDescriptor* d = entry();
    if (!d) throw PluginLoadError(key, LoadStage::NotAPlugin, std::string(kPluginSymbol) + " returned no descriptor");

    // Handshake, in order: size, SDK version, build tag. Only plain data is read until it passes.
    std::uint32_t size = 0;
    std::memcpy(&size, d, sizeof size);
    if (size != sizeof(PluginDescriptor))
      throw PluginLoadError(key, LoadStage::DescriptorSize,
                            "descriptor is " + std::to_string(size) + " bytes, host expects " +
                                std::to_string(sizeof(PluginDescriptor)) + " (built against an incompatible SDK)");
    const bool pre1 = FULLBACK_SDK_VERSION_MAJOR == 0;
    const bool version_ok = d->sdk_major == FULLBACK_SDK_VERSION_MAJOR &&
                            (pre1 ? d->sdk_minor == FULLBACK_SDK_VERSION_MINOR : d->sdk_minor <= FULLBACK_SDK_VERSION_MINOR);
    if (!version_ok)
      throw PluginLoadError(key, LoadStage::SdkVersion,
                            "built for SDK " + version_str(d->sdk_major, d->sdk_minor, d->sdk_patch) + ", host provides " +
                                version_str(FULLBACK_SDK_VERSION_MAJOR, FULLBACK_SDK_VERSION_MINOR, FULLBACK_SDK_VERSION_PATCH) +
                                (pre1 ? " (same major.minor required before 1.0)" : " (same major and a minor <= the host's required)"));
    const std::string tag = d->build_tag ? d->build_tag : "";
    if (tag != host_build_tag())
      throw PluginLoadError(key, LoadStage::BuildTag,
                            "built with '" + tag + "', host was built with '" + std::string(host_build_tag()) + "'");
    const auto kind_value = static_cast<std::uint32_t>(d->kind);
    if (kind_value < 1 || kind_value > 4)
      throw PluginLoadError(key, LoadStage::WrongKind, "unknown plugin kind " + std::to_string(kind_value));
    if (!d->create) throw PluginLoadError(key, LoadStage::NotAPlugin, "descriptor has no create function");

    // Copy everything the host keeps: nothing may point into the library once it could unload.
    PluginInfo info;
    info.file = key;
    info.name = d->name ? d->name : "";
    info.kind = d->kind;
    info.sdk_major = d->sdk_major;
    info.sdk_minor = d->sdk_minor;
    info.sdk_patch = d->sdk_patch;
    info.build_tag = tag;
    for (std::uint32_t i = 0; i < d->param_count && d->params; ++i) {
      const ParamSpec& s = d->params[i];
      info.params.push_back({s.name ? s.name : "", s.type ? s.type : "", s.default_text ? s.default_text : "", s.doc ? s.doc : ""});
    }
    lib = std::make_shared<const LoadedLibrary>(std::shared_ptr<void>(dl, dl.get()), std::move(info), d->create);
    cache_[key] = lib;
  }
  if (expected && lib->info().kind != *expected)
    throw PluginLoadError(key, LoadStage::WrongKind,
                          "is a " + std::string(plugin_kind_name(lib->info().kind)) + " plugin, expected a " +
                              std::string(plugin_kind_name(*expected)) + " plugin");
  return lib;
}

std::unique_ptr<Plugin> PluginRegistry::create_plugin(const LoadedLibrary& lib, PluginKind kind, const PluginContext& ctx,
                                                      const Params& params) {
  const PluginInfo& info = lib.info();
  const std::string file = info.file.string();
  if (info.kind != kind)
    throw PluginLoadError(file, LoadStage::WrongKind,
                          "is a " + std::string(plugin_kind_name(info.kind)) + " plugin, expected a " +
                              std::string(plugin_kind_name(kind)) + " plugin");
  Params p = params;
  p.set_owner(std::string(plugin_kind_name(kind)) + " plugin '" + info.name + "'");
  // Exceptions are turned into host-owned text inside the handler: their vtables live in the plugin.
  std::string failure;
  LoadStage stage = LoadStage::FactoryThrew;
  std::unique_ptr<Plugin> obj;
  try {
    obj = lib.create_fn()(ctx, p);
    if (!obj) failure = "create returned no object";
    else p.check_all_read(info.param_names());
  } catch (const ParamError& e) {
    stage = LoadStage::BadParams;
    failure = e.what();
  } catch (const std::exception& e) {
    failure = std::string("creating ") + std::string(plugin_kind_name(kind)) + " plugin '" + info.name + "' threw: " + e.what();
  } catch (...) {
    failure = std::string("creating ") + std::string(plugin_kind_name(kind)) + " plugin '" + info.name + "' threw a non-standard exception";
  }
  if (!failure.empty()) {
    obj.reset();
    throw PluginLoadError(file, stage, failure);
  }
  return obj;
}

}  // namespace fullback::host
