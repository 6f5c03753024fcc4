#include <fullback/sdk/predictor.h>

#include <charconv>

#include <fullback/sdk/behaviours.h>

namespace fullback {

std::string_view output_kind_name(OutputKind k) {
  switch (k) {
    case OutputKind::Probabilities: return "probabilities";
    case OutputKind::Values: return "values";
  }
  return "unknown";
}

std::size_t PredictorOutput::argmax(std::span<const double> all) const {
  const std::span<const double> v = of(all);
  std::size_t best = 0;
  for (std::size_t i = 1; i < v.size(); ++i)
    if (v[i] > v[best]) best = i;
  return best;
}

int PredictorOutput::argmax_label_int(std::span<const double> all, int fallback) const {
  const std::size_t i = argmax(all);
  if (i >= labels.size()) return fallback;
  const std::string& l = labels[i];
  int value = 0;
  const auto [end, ec] = std::from_chars(l.data(), l.data() + l.size(), value);
  return ec == std::errc() && end == l.data() + l.size() ? value : fallback;
}

const PredictorOutput* PredictorSpec::find(std::string_view name) const {
  for (const auto& o : outputs)
    if (o.name == name) return &o;
  return nullptr;
}

PredictorError::PredictorError(const std::string& msg) : ParamError(msg) {}
PredictorError::~PredictorError() = default;

Predictor::~Predictor() = default;

void Predictor::predict_batch(std::span<const WorldView> worlds, std::span<double> out) const {
  const std::size_t n = output_size();
  for (std::size_t i = 0; i < worlds.size() && (i + 1) * n <= out.size(); ++i) predict(worlds[i], out.subspan(i * n, n));
}

const PredictorOutput& Predictor::require_output(std::string_view name, OutputKind kind, std::size_t size) const {
  const PredictorSpec& s = spec();
  const std::string who = s.model.empty() ? std::string("the predictor") : "predictor " + s.model;
  const PredictorOutput* o = s.find(name);
  if (!o) {
    std::string have;
    for (const auto& x : s.outputs) have += (have.empty() ? "" : ", ") + x.name;
    throw PredictorError(who + " has no output '" + std::string(name) + "' (it has: " + (have.empty() ? "none" : have) + ")");
  }
  if (o->kind != kind)
    throw PredictorError(who + ": output '" + o->name + "' holds " + std::string(output_kind_name(o->kind)) + ", not " +
                         std::string(output_kind_name(kind)));
  if (size != 0 && o->size != size)
    throw PredictorError(who + ": output '" + o->name + "' has " + std::to_string(o->size) + " values, expected " +
                         std::to_string(size));
  return *o;
}

WorldView world_for(const PluginContext& ctx, const Predictor& p, const WorldView& caller) {
  if (caller.source() == p.world()) return caller;
  if (const WorldState* w = ctx.world(p.world())) return WorldView(*w);
  return caller;
}

const Predictor& PluginContext::require_predictor(std::string_view name) const {
  if (const Predictor* p = predictor(name)) return *p;
  throw PredictorError("no predictor '" + std::string(name) + "' is configured for role '" + std::string(role()) +
                       "' (add a [predictors." + std::string(name) + "] table to the role file)");
}

const WorldState* PluginContext::world(WorldSource) const { return nullptr; }

}  // namespace fullback
