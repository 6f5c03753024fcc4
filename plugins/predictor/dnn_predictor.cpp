// dnn (predictor): a dense network from a weights file (fullback-dnn v1 or CppDNN text, see
// docs/predictors.md). Its outputs are the file's named outputs; the world it reads is the
// file's `world` unless the TOML table sets `world =`.
//
// Its input is computed from the world view:
//  - a file with a schema hash reads the dataset features (sdk/features: the extractor the
//    dataset writer uses), in the file's sorting, normalised by the schema; the hash must be
//    this build's schema hash and the inputs its feature count;
//  - a file with "schema none" (and a CppDNN file) reads the basic input: ball x, y, vx, vy,
//    self x, y (own-team frame), for small hand-made or toy models.
// The file's own `normalize` is applied after either (by the evaluator).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <fullback/dnn/model.h>
#include <fullback/sdk/features/extractor.h>
#include <fullback/sdk/features/schema.h>
#include <fullback/sdk/features/sorting.h>
#include <fullback/sdk/plugin.h>

namespace {

using namespace fullback;

constexpr std::size_t kBasicInputs = 6;

void basic_input(const WorldView& w, float* dst) {
  const BallInfo& b = w.ball();
  const Vec2 self = w.self().pos;
  const std::array<double, kBasicInputs> f{b.pos.x, b.pos.y, b.vel.x, b.vel.y, self.x, self.y};
  for (std::size_t i = 0; i < kBasicInputs; ++i) dst[i] = static_cast<float>(f[i]);
}

dnn::Model load(const Params& p) {
  const std::string file = p.get_path("weights");
  dnn::LoadOptions opt;
  opt.expected_schema = features::dataset_schema().hash();
  try {
    return dnn::load_model(file, opt);
  } catch (const dnn::ModelError& e) {
    throw ParamError(p.find("weights")->where.str() + ": weights for " + p.owner() + ": " + e.what());
  }
}

class DnnPredictor final : public Predictor {
 public:
  static constexpr std::array kParams{
      ParamSpec{"weights", "path", "", "network file (fullback-dnn v1 or CppDNN), relative to the TOML file"},
      ParamSpec{"max_batch", "int", "32", "samples per network call in batch queries (scratch memory is sized for it)"},
  };

  DnnPredictor(const PluginContext&, const Params& p)
      : model_(load(p)),
        max_batch_(static_cast<std::size_t>(p.get<int>("max_batch", {.min = 1, .max = 4096, .fallback = 32}))),
        eval_(model_, max_batch_) {
    const std::size_t expected = model_.schema_hash ? static_cast<std::size_t>(features::kFeatureCount) : kBasicInputs;
    if (model_.input_size() != expected)
      throw ParamError(p.find("weights")->where.str() + ": weights for " + p.owner() + ": " + model_.file + " has " +
                       std::to_string(model_.input_size()) + " inputs, expected " + std::to_string(expected) +
                       (model_.schema_hash ? " (the feature schema's features)" : " (schema none: ball x, y, vx, vy, self x, y)"));
    if (model_.schema_hash) {
      sorting_ = model_.sorting.empty() ? std::nullopt : features::parse_sorting(model_.sorting);
      raw_.resize(features::kFeatureCount);
    }
    spec_.model = "dnn weights " + model_.file;
    spec_.world = model_.world;
    spec_.schema_hash = model_.schema_hash;
    spec_.sorting = model_.sorting;
    spec_.input_size = model_.input_size();
    spec_.output_size = model_.output_size();
    for (const auto& o : model_.outputs)
      spec_.outputs.push_back(PredictorOutput{o.name,
                                              o.transform == dnn::OutputDef::Transform::Softmax ? OutputKind::Probabilities
                                                                                                : OutputKind::Values,
                                              o.offset, o.size, o.labels});
    // A CppDNN file ending in softmax: its one output is a distribution.
    if (model_.format == dnn::ModelFormat::CppDnn && model_.net.layers().back().activation() == dnn::Activation::Softmax)
      spec_.outputs.front().kind = OutputKind::Probabilities;
    in_.resize(max_batch_ * spec_.input_size);
    out_.resize(max_batch_ * spec_.output_size);
  }

  const PredictorSpec& spec() const override { return spec_; }

  void predict(const WorldView& w, std::span<double> out) const override {
    input(w, in_.data());
    run(1, out);
  }

  void predict_batch(std::span<const WorldView> worlds, std::span<double> out) const override {
    const std::size_t n_out = spec_.output_size;
    for (std::size_t done = 0; done < worlds.size() && (done + 1) * n_out <= out.size();) {
      std::size_t n = std::min(max_batch_, worlds.size() - done);
      n = std::min(n, out.size() / n_out - done);
      for (std::size_t i = 0; i < n; ++i) input(worlds[done + i], in_.data() + i * spec_.input_size);
      run(n, out.subspan(done * n_out, n * n_out));
      done += n;
    }
  }

 private:
  // One sample's network input (before the file's normalize) into dst.
  void input(const WorldView& w, float* dst) const {
    if (!model_.schema_hash) return basic_input(w, dst);
    const std::span<float> x(dst, features::kFeatureCount);
    if (!sorting_) {
      features::extract_features(w, x);
    } else {
      features::extract_features(w, raw_);
      features::apply_sorting(raw_, *sorting_, x);
    }
    features::normalise_features(x);
  }

  void run(std::size_t n, std::span<double> out) const {
    eval_.run({in_.data(), n * spec_.input_size}, n, {out_.data(), n * spec_.output_size});
    const std::size_t m = std::min(out.size(), n * spec_.output_size);
    for (std::size_t i = 0; i < m; ++i) out[i] = out_[i];
  }

  dnn::Model model_;
  std::size_t max_batch_;
  PredictorSpec spec_;
  // Scratch memory sized at load time: queries allocate nothing (one object per player).
  mutable dnn::Evaluator eval_;
  std::optional<features::Sorting> sorting_;
  mutable std::vector<float> in_, out_, raw_;
};

}  // namespace

FULLBACK_PLUGIN(predictor, "dnn", DnnPredictor)
