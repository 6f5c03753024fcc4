#pragma once
// Predictors: a world view in, named and typed outputs out (a distribution over the pass
// receiver's number, a target position, ...). Several may be loaded per player, each under a
// name chosen in TOML; behaviours find them through PluginContext::predictor() when they are
// created, check there that the outputs they need exist, and query them every cycle:
//
//   // constructor: a missing predictor or output is a load-time error naming both
//   pred_ = &ctx.require_predictor("receiver");
//   unum_ = &pred_->require_output("target_unum", OutputKind::Probabilities);
//   out_.resize(pred_->output_size());
//   // decide(): nothing allocates
//   pred_->predict(world_for(ctx_, *pred_, w), out_);
//   const int receiver = unum_->argmax_label_int(out_);
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <fullback/sdk/export.h>
#include <fullback/sdk/plugin_base.h>
#include <fullback/sdk/plugin_params.h>
#include <fullback/sdk/world_view.h>

namespace fullback {

class PluginContext;

/// What the values of one output are.
enum class OutputKind : std::uint8_t {
  Probabilities,  ///< a distribution over the output's labels (non-negative, sums to 1)
  Values,         ///< plain numbers (a position, an angle, a speed, ...)
};
FULLBACK_SDK_API std::string_view output_kind_name(OutputKind k);  ///< "probabilities", "values"

/// One named output: the slice [offset, offset + size) of the predictor's output vector.
struct FULLBACK_SDK_API PredictorOutput {
  std::string name;                 ///< "category", "target_unum", "target_pos", ...
  OutputKind kind = OutputKind::Values;
  std::size_t offset = 0;
  std::size_t size = 0;
  std::vector<std::string> labels;  ///< one per value ("1".."11", "hold", "x", ...), or none

  /// This output's values within a whole output vector.
  std::span<const double> of(std::span<const double> all) const { return all.subspan(offset, size); }
  /// Index (within this output) of its largest value; 0 for an empty output.
  std::size_t argmax(std::span<const double> all) const;
  /// The label of the largest value read as an integer (e.g. a shirt number), or `fallback` when
  /// the labels are no integers.
  int argmax_label_int(std::span<const double> all, int fallback = 0) const;
};

/// What a predictor reads and writes. Fixed once the predictor is loaded.
struct FULLBACK_SDK_API PredictorSpec {
  std::string model;                          ///< for messages: "dnn weights config/models/receiver.txt"
  WorldSource world = WorldSource::Noisy;     ///< the world the model was made for
  std::optional<std::uint64_t> schema_hash;   ///< the dataset feature schema of its input; none: its own input
  std::string sorting;                        ///< the input's player sorting ("unum", "x_fk", ...); "" = none
  std::size_t input_size = 0;
  std::size_t output_size = 0;                ///< the whole output vector, all outputs together
  std::vector<PredictorOutput> outputs;

  const PredictorOutput* find(std::string_view name) const;
};

/// A predictor lacks what a behaviour asks of it. A configuration error: raised while loading.
class FULLBACK_SDK_API PredictorError : public ParamError {
 public:
  explicit PredictorError(const std::string& msg);
  ~PredictorError() override;
};

/// Maps a world view to named outputs. One object per player; queries are const but a
/// predictor may keep a scratch workspace, so one object is not queried from two threads.
class FULLBACK_SDK_API Predictor : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::Predictor;
  ~Predictor() override;

  virtual const PredictorSpec& spec() const = 0;
  std::size_t output_size() const { return spec().output_size; }

  /// The world it reads: its TOML table's `world =`, else the one its model was made for.
  WorldSource world() const { return world_.value_or(spec().world); }
  /// Set by the host from the TOML table, before any behaviour sees the predictor.
  void set_world(WorldSource w) { world_ = w; }

  /// Single query: writes output_size() values into `out` (at least that long). Allocates nothing.
  virtual void predict(const WorldView& world, std::span<double> out) const = 0;
  /// Batch query (e.g. scoring many candidate states in one call): `out` holds worlds.size()
  /// rows of output_size() values. The default makes one single query per world.
  virtual void predict_batch(std::span<const WorldView> worlds, std::span<double> out) const;

  /// The output called `name`, of that kind (and of `size` values unless 0); otherwise a
  /// PredictorError naming the outputs this predictor has. Call it when loading, not per cycle.
  const PredictorOutput& require_output(std::string_view name, OutputKind kind, std::size_t size = 0) const;

 private:
  std::optional<WorldSource> world_;
};

/// The view predictor `p` should read this cycle: `caller` when it is of p's world, else that
/// world from the host (ctx.world()); `caller` again when the host has none (no fullstate).
FULLBACK_SDK_API WorldView world_for(const PluginContext& ctx, const Predictor& p, const WorldView& caller);

}  // namespace fullback
