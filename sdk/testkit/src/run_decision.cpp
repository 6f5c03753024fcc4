#include <fullback/testkit/run_decision.h>

#include <cstring>
#include <stdexcept>

namespace fullback::testkit {

TestContext::TestContext(std::string role, int unum) : role_(std::move(role)), unum_(unum) {}
TestContext::~TestContext() = default;

const Predictor* TestContext::predictor(std::string_view name) const {
  auto it = predictors_.find(name);
  return it == predictors_.end() ? nullptr : it->second;
}

void TestContext::add_predictor(std::string name, const Predictor& p) { predictors_[std::move(name)] = &p; }

const WorldState* TestContext::world(WorldSource source) const { return worlds_[source == WorldSource::Fullstate ? 1 : 0]; }
void TestContext::set_world(WorldSource source, const WorldState* state) { worlds_[source == WorldSource::Fullstate ? 1 : 0] = state; }

namespace {
std::string owner_of(const PluginDescriptor& d) {
  return std::string(plugin_kind_name(d.kind)) + " plugin '" + (d.name ? d.name : "?") + "'";
}
}  // namespace

Params params_for(const PluginDescriptor& d, std::string_view toml_text, std::string_view source_name) {
  return Params::from_toml(toml_text, source_name, owner_of(d));
}

std::unique_ptr<Plugin> create_plugin(const PluginDescriptor& d, const Params& params, const PluginContext& ctx) {
  if (d.size != sizeof(PluginDescriptor)) throw std::runtime_error("testkit: descriptor size differs from this SDK's");
  if (d.sdk_major != FULLBACK_SDK_VERSION_MAJOR || d.sdk_minor != FULLBACK_SDK_VERSION_MINOR)
    throw std::runtime_error("testkit: plugin built for another SDK version");
  if (std::strcmp(d.build_tag, FULLBACK_BUILD_TAG) != 0)
    throw std::runtime_error(std::string("testkit: build tag '") + d.build_tag + "' differs from '" FULLBACK_BUILD_TAG "'");
  Params p = params;
  if (p.owner() == "plugin") p.set_owner(owner_of(d));
  std::unique_ptr<Plugin> plugin = d.create(ctx, p);
  std::vector<std::string> declared;
  for (std::uint32_t i = 0; i < d.param_count; ++i) declared.emplace_back(d.params[i].name);
  p.check_all_read(declared);
  return plugin;
}

Decision decide_once(Plugin& plugin, const Scenario& scenario, const KickDecision* kick) {
  Decision out;
  const WorldView view = scenario.view();
  Actions act(out.commands, view);
  if (auto* m = dynamic_cast<MoveBehaviour*>(&plugin)) {
    m->decide(view, act);
  } else if (auto* k = dynamic_cast<KickBehaviour*>(&plugin)) {
    out.kick = k->decide(view, act);
    apply_kick_decision(*out.kick, act);
  } else if (auto* v = dynamic_cast<ViewBehaviour*>(&plugin)) {
    out.view = v->decide(view, out.commands, kick);
    apply_view_decision(*out.view, act);
  } else if (auto* p = dynamic_cast<Predictor*>(&plugin)) {
    out.prediction.assign(p->output_size(), 0.0);
    p->predict(view, out.prediction);
  } else {
    throw std::runtime_error("testkit: plugin implements none of the four interfaces");
  }
  return out;
}

Decision run_decision(const PluginDescriptor& d, const Params& params, const Scenario& scenario, const PluginContext* ctx,
                      const KickDecision* kick) {
  const TestContext own_ctx("test", scenario.state().self.unum);
  std::unique_ptr<Plugin> plugin = create_plugin(d, params, ctx ? *ctx : own_ctx);
  return decide_once(*plugin, scenario, kick);
}

}  // namespace fullback::testkit
