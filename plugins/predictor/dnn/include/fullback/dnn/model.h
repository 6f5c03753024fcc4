#pragma once
// A network with what it needs to be used: input normalisation, the feature schema and sorting
// of its input, the world it was made for, and named outputs. Read from two text formats:
//
//  - our own, versioned ("fullback-dnn 1" ...; docs/predictors.md), written by the training code;
//  - CppDNN's ("# Layer Numbers: L" ..., Keras weights exported by its script): no schema, no
//    normalisation, one output "output".
//
// Loading is strict: any deviation (truncation, shapes that do not chain, an unknown
// activation, a NaN or infinite number, a schema hash other than the expected one, anything
// after the end) is a ModelError whose message starts with "file:line: " and says what was
// expected. CppDNN itself accepts all of these silently.
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <fullback/dnn/network.h>
#include <fullback/sdk/world_state.h>

namespace fullback::dnn {

class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class ModelFormat : std::uint8_t { FullbackV1, CppDnn };
std::string_view model_format_name(ModelFormat f);  ///< "fullback-dnn 1", "cppdnn"

/// One named slice of the network's output, and how its raw values are turned into the output.
struct OutputDef {
  enum class Transform : std::uint8_t { Identity, Softmax };  ///< softmax: over the slice
  std::string name;
  Transform transform = Transform::Identity;
  std::size_t offset = 0;
  std::size_t size = 0;
  std::vector<std::string> labels;  ///< size labels, or none
};

struct Model {
  std::string file;
  ModelFormat format = ModelFormat::FullbackV1;
  std::optional<std::uint64_t> schema_hash;  ///< none: not a dataset schema's input
  std::string sorting;                       ///< "" = none
  WorldSource world = WorldSource::Noisy;
  std::vector<float> shift, scale;           ///< x' = (x - shift) * scale; empty for CppDNN files
  Network net;
  std::vector<OutputDef> outputs;

  std::size_t input_size() const { return net.input_size(); }
  std::size_t output_size() const { return net.output_size(); }
  const OutputDef* find_output(std::string_view name) const;
};

struct LoadOptions {
  /// When set, a file with another schema hash is refused ("none" is accepted unless require_schema).
  std::optional<std::uint64_t> expected_schema;
  bool require_schema = false;         ///< refuse "schema none" (and CppDNN files)
  bool refuse_unknown_schema = false;  ///< refuse any schema hash when expected_schema is empty
};

/// Reads either format (told apart by the first line). Throws ModelError.
Model load_model(const std::string& path, const LoadOptions& opt = {});
/// The same from text; `name` stands for the file in messages.
Model parse_model(std::string_view text, std::string_view name, const LoadOptions& opt = {});

/// "0123456789abcdef"
std::string schema_hex(std::uint64_t h);
/// Layers, inputs, normalisation, outputs and schema, as `fullback-plugin info` prints them.
std::string describe(const Model& m);

/// Runs a model the way a predictor does: normalisation, network, output transforms. Owns its
/// scratch memory; run() allocates nothing.
class Evaluator {
 public:
  explicit Evaluator(const Model& m, std::size_t max_batch = 1);
  /// `in`: batch rows of input_size() raw values (after the schema's own normalisation);
  /// `out`: batch rows of output_size() values.
  void run(std::span<const float> in, std::size_t batch, std::span<float> out);
  const Model& model() const { return *m_; }
  Workspace& workspace() { return ws_; }

 private:
  const Model* m_;
  std::size_t max_batch_;
  Workspace ws_;
  std::vector<float> normalized_;
};

}  // namespace fullback::dnn
