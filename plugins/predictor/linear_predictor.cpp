// linear (predictor): y = W * [1, ball.x, ball.y, ball.vx, ball.vy, self.x, self.y].
// The weights file holds "rows 7" on its first line, then one row of 7 numbers per output;
// '#' starts a comment. A file with other dimensions or non-numbers is a parameter error.
// Its one output is "values" (plain numbers, one per row).
#include <array>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fullback/sdk/plugin.h>

namespace {

using namespace fullback;

constexpr std::size_t kFeatures = 7;

class LinearPredictor final : public Predictor {
 public:
  static constexpr std::array kParams{
      ParamSpec{"weights", "path", "", "weights file, relative to the TOML file it is named in"},
  };

  LinearPredictor(const PluginContext&, const Params& p) {
    const std::string file = p.get_path("weights");
    const std::string where = p.find("weights")->where.str() + ": weights file '" + file + "' for " + p.owner();
    std::ifstream in(file);
    if (!in) throw ParamError(where + ": cannot open it");
    std::string line;
    std::size_t rows = 0, cols = 0, line_no = 0;
    while (std::getline(in, line)) {
      ++line_no;
      if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
      std::istringstream ls(line);
      std::vector<double> nums;
      double x = 0;
      while (ls >> x) nums.push_back(x);
      if (!ls.eof()) throw ParamError(where + ": line " + std::to_string(line_no) + " holds something that is not a number");
      if (nums.empty()) continue;
      if (rows == 0) {
        if (nums.size() != 2 || nums[0] < 1 || nums[1] != kFeatures)
          throw ParamError(where + ": line " + std::to_string(line_no) + " must be \"<rows> 7\"");
        rows = static_cast<std::size_t>(nums[0]);
        cols = kFeatures;
        continue;
      }
      if (nums.size() != cols)
        throw ParamError(where + ": line " + std::to_string(line_no) + " has " + std::to_string(nums.size()) + " numbers, expected 7");
      weights_.insert(weights_.end(), nums.begin(), nums.end());
    }
    if (rows == 0 || weights_.size() != rows * cols)
      throw ParamError(where + ": expected " + std::to_string(rows) + " rows of weights, found " + std::to_string(weights_.size() / kFeatures));
    rows_ = rows;
    spec_.model = "linear weights " + file;
    spec_.input_size = kFeatures;
    spec_.output_size = rows;
    spec_.outputs.push_back(PredictorOutput{"values", OutputKind::Values, 0, rows, {}});
  }

  const PredictorSpec& spec() const override { return spec_; }

  void predict(const WorldView& w, std::span<double> out) const override {
    const BallInfo& b = w.ball();
    const Vec2 self = w.self().pos;
    const std::array<double, kFeatures> f{1.0, b.pos.x, b.pos.y, b.vel.x, b.vel.y, self.x, self.y};
    const std::size_t n = out.size() < rows_ ? out.size() : rows_;
    for (std::size_t r = 0; r < n; ++r) {
      double y = 0;
      for (std::size_t c = 0; c < kFeatures; ++c) y += weights_[r * kFeatures + c] * f[c];
      out[r] = y;
    }
  }

 private:
  std::vector<double> weights_;
  std::size_t rows_ = 0;
  PredictorSpec spec_;
};

}  // namespace

FULLBACK_PLUGIN(predictor, "linear", LinearPredictor)
