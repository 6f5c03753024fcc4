#include <fullback/dnn/model.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace fullback::dnn {

namespace {

// ---- helpers shared by both readers ---------------------------------------------------------

[[noreturn]] void fail(std::string_view file, std::size_t line, const std::string& what) {
  throw ModelError(std::string(file) + ":" + std::to_string(line) + ": " + what);
}

// A number as the file wrote it; nullopt when the token is not one. NaN and Inf parse (and are
// then refused by the caller, with a better message than "not a number").
std::optional<float> parse_float(std::string_view t) {
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  float v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec == std::errc::result_out_of_range) return t.front() == '-' ? -INFINITY : INFINITY;
  if (ec != std::errc() || end != t.data() + t.size()) return std::nullopt;
  return v;
}

std::optional<std::size_t> parse_count(std::string_view t) {
  std::size_t v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size()) return std::nullopt;
  return v;
}

constexpr std::size_t kMaxUnits = 1u << 16;  // a layer wider than this is a broken file

void check_layer_shape(std::string_view file, std::size_t line, std::size_t index, std::size_t out, std::size_t in,
                       std::size_t prev_out) {
  if (out == 0 || in == 0 || out > kMaxUnits || in > kMaxUnits)
    fail(file, line, "layer " + std::to_string(index) + " has " + std::to_string(out) + " outputs and " +
                         std::to_string(in) + " inputs (expected 1.." + std::to_string(kMaxUnits) + " each)");
  if (prev_out != 0 && in != prev_out)
    fail(file, line, "layer " + std::to_string(index) + " has " + std::to_string(in) + " inputs, expected " +
                         std::to_string(prev_out) + " (the outputs of layer " + std::to_string(index - 1) + ")");
}

// ---- our own format: whitespace-separated tokens, '#' comments ----------------------------

struct Token {
  std::string_view text;
  std::size_t line = 0;
};

class Tokens {
 public:
  Tokens(std::string_view text, std::string_view file) : file_(file) {
    std::size_t line = 1, i = 0;
    while (i < text.size()) {
      const char c = text[i];
      if (c == '\n') { ++line; ++i; continue; }
      if (c == ' ' || c == '\t' || c == '\r') { ++i; continue; }
      if (c == '#') { while (i < text.size() && text[i] != '\n') ++i; continue; }
      const std::size_t start = i;
      while (i < text.size() && text[i] != ' ' && text[i] != '\t' && text[i] != '\r' && text[i] != '\n' && text[i] != '#') ++i;
      tokens_.push_back({text.substr(start, i - start), line});
    }
    last_line_ = line;
  }

  bool done() const { return pos_ >= tokens_.size(); }
  const Token& peek() const { return tokens_[pos_]; }
  std::size_t line() const { return done() ? last_line_ : tokens_[pos_].line; }

  // The next token; at the end of the file, an error saying what was expected there.
  const Token& next(std::string_view expected) {
    if (done()) fail(file_, last_line_, "file ends where " + std::string(expected) + " was expected (truncated?)");
    return tokens_[pos_++];
  }
  void keyword(std::string_view kw) {
    std::string quoted(1, '\'');  // not "'" + string: GCC 12 warns falsely (-Wrestrict)
    quoted.append(kw).push_back('\'');
    const Token& t = next(quoted);
    if (t.text != kw) fail(file_, t.line, "expected '" + std::string(kw) + "', found '" + std::string(t.text) + "'");
  }
  std::size_t count(std::string_view what) {
    const Token& t = next(what);
    const auto v = parse_count(t.text);
    if (!v) fail(file_, t.line, "expected " + std::string(what) + " (a whole number), found '" + std::string(t.text) + "'");
    return *v;
  }
  float number(const std::string& what) {
    const Token& t = next(what);
    const auto v = parse_float(t.text);
    if (!v) fail(file_, t.line, "expected " + what + " (a number), found '" + std::string(t.text) + "'");
    if (!std::isfinite(*v)) fail(file_, t.line, what + " is '" + std::string(t.text) + "', expected a finite number");
    return *v;
  }
  void numbers(std::vector<float>& dst, std::size_t n, const std::string& what) {
    dst.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      if (done())
        fail(file_, last_line_, "file ends inside " + what + ": expected " + std::to_string(n) + " values, found " +
                                     std::to_string(i) + " (truncated?)");
      dst[i] = number(what + " value " + std::to_string(i));
    }
  }

 private:
  std::string_view file_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  std::size_t last_line_ = 1;
};

Model parse_v1(std::string_view text, std::string_view file, const LoadOptions& opt) {
  Tokens t(text, file);
  Model m;
  m.file = std::string(file);
  m.format = ModelFormat::FullbackV1;
  t.keyword("fullback-dnn");
  {
    const Token& v = t.next("the format version");
    if (v.text != "1") fail(file, v.line, "format version '" + std::string(v.text) + "' is not supported (expected 1)");
  }
  t.keyword("schema");
  {
    const Token& s = t.next("a schema hash or 'none'");
    if (s.text != "none") {
      std::uint64_t h = 0;
      const bool hex = s.text.size() == 16 && std::all_of(s.text.begin(), s.text.end(), [](char c) {
        return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
      });
      if (!hex) fail(file, s.line, "schema '" + std::string(s.text) + "' is not 16 lowercase hex digits or 'none'");
      std::from_chars(s.text.data(), s.text.data() + s.text.size(), h, 16);
      m.schema_hash = h;
    }
    if (!m.schema_hash && opt.require_schema)
      fail(file, s.line, "schema none, expected a dataset feature schema hash" +
                             (opt.expected_schema ? " (" + schema_hex(*opt.expected_schema) + ")" : std::string()));
    if (m.schema_hash && opt.expected_schema && *m.schema_hash != *opt.expected_schema)
      fail(file, s.line, "schema " + std::string(s.text) + " does not match the feature schema of this build, expected " +
                             schema_hex(*opt.expected_schema) + " (the network was trained on other features)");
    if (m.schema_hash && !opt.expected_schema && opt.refuse_unknown_schema)
      fail(file, s.line, "schema " + std::string(s.text) + ": this build has no dataset feature extractor, expected 'none'");
  }
  t.keyword("sorting");
  {
    static constexpr std::string_view kSortings[] = {"x", "x_fk", "unum", "unum_fk", "afc", "afc_fk", "ak", "ak_fk", "akg", "akg_fk"};
    const Token& s = t.next("a sorting name or 'none'");
    if (s.text != "none") {
      if (std::find(std::begin(kSortings), std::end(kSortings), s.text) == std::end(kSortings))
        fail(file, s.line, "unknown sorting '" + std::string(s.text) +
                               "' (expected none, x, x_fk, unum, unum_fk, afc, afc_fk, ak, ak_fk, akg or akg_fk)");
      m.sorting = std::string(s.text);
    }
  }
  t.keyword("world");
  {
    const Token& w = t.next("'noisy' or 'fullstate'");
    if (w.text == "noisy") m.world = WorldSource::Noisy;
    else if (w.text == "fullstate") m.world = WorldSource::Fullstate;
    else fail(file, w.line, "world '" + std::string(w.text) + "' (expected noisy or fullstate)");
  }
  t.keyword("inputs");
  const std::size_t line_inputs = t.line();
  const std::size_t n_in = t.count("the number of inputs");
  if (n_in == 0 || n_in > kMaxUnits) fail(file, line_inputs, "inputs must be 1.." + std::to_string(kMaxUnits));
  t.keyword("normalize");
  t.numbers(m.shift, n_in, "the normalize shifts");
  t.numbers(m.scale, n_in, "the normalize scales");
  t.keyword("layers");
  const std::size_t line_layers = t.line();
  const std::size_t n_layers = t.count("the number of layers");
  if (n_layers == 0 || n_layers > 64) fail(file, line_layers, "layers must be 1..64");
  std::vector<DenseLayer> layers;
  std::vector<float> w, b;
  std::size_t prev_out = n_in;
  for (std::size_t l = 0; l < n_layers; ++l) {
    t.keyword("layer");
    const Token& a = t.next("an activation");
    const auto act = parse_activation(a.text);
    if (!act) fail(file, a.line, "unknown activation '" + std::string(a.text) + "' (expected " + std::string(activation_names()) + ")");
    const std::size_t line_shape = t.line();
    const std::size_t out = t.count("the layer's outputs");
    const std::size_t in = t.count("the layer's inputs");
    if (l == 0 && in != n_in)
      fail(file, line_shape, "layer 0 has " + std::to_string(in) + " inputs, expected " + std::to_string(n_in) + " (the 'inputs' line)");
    check_layer_shape(file, line_shape, l, out, in, prev_out);
    t.numbers(w, out * in, "the weights of layer " + std::to_string(l));
    t.numbers(b, out, "the biases of layer " + std::to_string(l));
    layers.emplace_back(*act, out, in, w, b);
    prev_out = out;
  }
  m.net = Network(std::move(layers));
  t.keyword("outputs");
  const std::size_t n_outputs = t.count("the number of outputs");
  for (std::size_t k = 0; k < n_outputs; ++k) {
    t.keyword("output");
    OutputDef o;
    const Token& name = t.next("an output name");
    const std::size_t line = name.line;
    o.name = std::string(name.text);
    if (m.find_output(o.name)) fail(file, line, "output '" + o.name + "' is named twice");
    const Token& tr = t.next("a transform");
    if (tr.text == "softmax") o.transform = OutputDef::Transform::Softmax;
    else if (tr.text == "identity") o.transform = OutputDef::Transform::Identity;
    else fail(file, tr.line, "unknown transform '" + std::string(tr.text) + "' (expected softmax or identity)");
    o.offset = t.count("the output's offset");
    o.size = t.count("the output's size");
    if (o.size == 0 || o.offset + o.size > m.output_size())
      fail(file, line, "output '" + o.name + "' covers values " + std::to_string(o.offset) + ".." +
                           std::to_string(o.offset + o.size) + ", expected a non-empty part of the network's " +
                           std::to_string(m.output_size()) + " outputs");
    // Labels: the rest of the output's line.
    while (!t.done() && t.peek().line == line) o.labels.emplace_back(t.next("a label").text);
    if (!o.labels.empty() && o.labels.size() != o.size)
      fail(file, line, "output '" + o.name + "' has " + std::to_string(o.labels.size()) + " labels, expected " +
                           std::to_string(o.size) + " or none");
    m.outputs.push_back(std::move(o));
  }
  t.keyword("end");
  if (!t.done())
    fail(file, t.peek().line, "unexpected '" + std::string(t.peek().text) + "' after 'end' (expected nothing more)");
  return m;
}

// ---- CppDNN's format: line by line -------------------------------------------------------

class Lines {
 public:
  Lines(std::string_view text, std::string_view file) : text_(text), file_(file) {}

  // The next line, trimmed; at the end, an error saying what was expected.
  std::string_view next(std::string_view expected) {
    if (pos_ >= text_.size())
      fail(file_, line_ + 1, "file ends where " + std::string(expected) + " was expected (truncated?)");
    const std::size_t eol = std::min(text_.find('\n', pos_), text_.size());
    std::string_view l = text_.substr(pos_, eol - pos_);
    pos_ = eol + 1;
    ++line_;
    while (!l.empty() && (l.back() == ' ' || l.back() == '\t' || l.back() == '\r')) l.remove_suffix(1);
    while (!l.empty() && (l.front() == ' ' || l.front() == '\t')) l.remove_prefix(1);
    return l;
  }
  void expect(std::string_view want, std::string_view what) {
    std::string expected(1, '\'');
    expected.append(want).append("' (").append(what).push_back(')');
    const std::string_view l = next(expected);
    if (l != want) fail(file_, line_, "expected '" + std::string(want) + "' (" + std::string(what) + "), found '" + std::string(l) + "'");
  }
  float number(const std::string& what) {
    const std::string_view l = next(what);
    const auto v = parse_float(l);
    if (!v) fail(file_, line_, "expected " + what + " (one number on the line), found '" + std::string(l) + "'");
    if (!std::isfinite(*v)) fail(file_, line_, what + " is '" + std::string(l) + "', expected a finite number");
    return *v;
  }
  // Only blank lines may follow the last layer.
  void finish() {
    while (pos_ < text_.size()) {
      const std::string_view l = next("");
      if (!l.empty()) fail(file_, line_, "unexpected '" + std::string(l.substr(0, 40)) + "' after the last layer (expected the end of the file)");
    }
  }
  std::size_t line() const { return line_; }

 private:
  std::string_view text_;
  std::string_view file_;
  std::size_t pos_ = 0;
  std::size_t line_ = 0;
};

Model parse_cppdnn(std::string_view text, std::string_view file, const LoadOptions& opt) {
  if (opt.require_schema)
    fail(file, 1, "a CppDNN file has no feature schema, expected a fullback-dnn file with one");
  Lines lines(text, file);
  Model m;
  m.file = std::string(file);
  m.format = ModelFormat::CppDnn;
  constexpr std::string_view kHead = "# Layer Numbers: ";
  const std::string_view head = lines.next("'# Layer Numbers: L'");
  const auto n_layers = head.starts_with(kHead) ? parse_count(head.substr(kHead.size())) : std::nullopt;
  if (!n_layers || *n_layers == 0 || *n_layers > 64)
    fail(file, 1, "expected '# Layer Numbers: L' with L in 1..64, found '" + std::string(head) + "'");
  std::vector<DenseLayer> layers;
  std::vector<float> w, b;
  std::size_t prev_out = 0;
  for (std::size_t l = 0; l < *n_layers; ++l) {
    lines.expect("# Layer Number: " + std::to_string(l), "the layer header");
    const std::string_view a = lines.next("an activation");
    const auto act = parse_activation(a);
    if (!act) fail(file, lines.line(), "unknown activation '" + std::string(a) + "' (expected " + std::string(activation_names()) + ")");
    const std::string_view shape = lines.next("'OUT IN'");
    std::size_t out = 0, in = 0;
    {
      const std::size_t sp = shape.find(' ');
      const auto o = parse_count(shape.substr(0, sp));
      const auto i = sp == std::string_view::npos ? std::nullopt : parse_count(shape.substr(sp + 1));
      if (!o || !i) fail(file, lines.line(), "expected 'OUT IN' (two whole numbers), found '" + std::string(shape) + "'");
      out = *o;
      in = *i;
    }
    check_layer_shape(file, lines.line(), l, out, in, prev_out);
    lines.expect("# W", "the weights header");
    // Input-major (Keras's kernel, in x out), stored as our row-major out x in.
    w.assign(out * in, 0.0f);
    for (std::size_t i = 0; i < in; ++i)
      for (std::size_t o = 0; o < out; ++o)
        w[o * in + i] = lines.number("weight (input " + std::to_string(i) + ", unit " + std::to_string(o) + ") of layer " + std::to_string(l));
    lines.expect("# B", "the biases header");
    b.resize(out);
    for (std::size_t o = 0; o < out; ++o) b[o] = lines.number("bias " + std::to_string(o) + " of layer " + std::to_string(l));
    layers.emplace_back(*act, out, in, w, b);
    prev_out = out;
  }
  lines.finish();
  m.net = Network(std::move(layers));
  m.outputs.push_back(OutputDef{"output", OutputDef::Transform::Identity, 0, m.output_size(), {}});
  return m;
}

}  // namespace

std::string_view model_format_name(ModelFormat f) { return f == ModelFormat::CppDnn ? "cppdnn" : "fullback-dnn 1"; }

const OutputDef* Model::find_output(std::string_view name) const {
  for (const auto& o : outputs)
    if (o.name == name) return &o;
  return nullptr;
}

std::string schema_hex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

Model parse_model(std::string_view text, std::string_view name, const LoadOptions& opt) {
  std::size_t i = 0;
  while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\r' || text[i] == '\n')) ++i;
  if (text.substr(i).starts_with("# Layer Numbers:")) return parse_cppdnn(text, name, opt);
  return parse_v1(text, name, opt);
}

Model load_model(const std::string& path, const LoadOptions& opt) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError(path + ": cannot open the network file");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_model(s.str(), path, opt);
}

std::string describe(const Model& m) {
  std::ostringstream os;
  os << "file:       " << m.file << "\n"
     << "format:     " << model_format_name(m.format) << "\n"
     << "schema:     " << (m.schema_hash ? schema_hex(*m.schema_hash) : std::string("none")) << "\n"
     << "sorting:    " << (m.sorting.empty() ? std::string("none") : m.sorting) << "\n"
     << "world:      " << (m.world == WorldSource::Fullstate ? "fullstate" : "noisy") << "\n"
     << "inputs:     " << m.input_size() << (m.shift.empty() ? "" : " (normalized)") << "\n"
     << "layers:     " << m.net.layers().size() << " (" << m.net.multiply_adds() << " multiply-adds)\n";
  std::size_t i = 0;
  for (const auto& l : m.net.layers())
    os << "  " << i++ << ": dense " << l.in() << " -> " << l.out() << " " << activation_name(l.activation()) << "\n";
  os << "outputs:    " << m.outputs.size() << " (" << m.output_size() << " values)\n";
  for (const auto& o : m.outputs) {
    os << "  " << o.name << ": " << (o.transform == OutputDef::Transform::Softmax ? "softmax" : "identity") << " ["
       << o.offset << ", " << o.offset + o.size << ")";
    if (!o.labels.empty()) {
      os << " labels";
      for (const auto& l : o.labels) os << " " << l;
    }
    os << "\n";
  }
  return os.str();
}

Evaluator::Evaluator(const Model& m, std::size_t max_batch)
    : m_(&m), max_batch_(std::max<std::size_t>(max_batch, 1)), ws_(m.net, max_batch_),
      normalized_(max_batch_ * m.input_size()) {}

void Evaluator::run(std::span<const float> in, std::size_t batch, std::span<float> out) {
  const std::size_t n_in = m_->input_size(), n_out = m_->output_size();
  if (in.size() < batch * n_in || out.size() < batch * n_out)
    throw std::invalid_argument("Evaluator::run: input or output too small");
  for (std::size_t done = 0; done < batch;) {
    const std::size_t n = std::min(max_batch_, batch - done);
    const float* x = in.data() + done * n_in;
    float* y = out.data() + done * n_out;
    if (!m_->shift.empty()) {
      for (std::size_t r = 0; r < n; ++r)
        for (std::size_t i = 0; i < n_in; ++i)
          normalized_[r * n_in + i] = (x[r * n_in + i] - m_->shift[i]) * m_->scale[i];
      x = normalized_.data();
    }
    m_->net.forward_batch({x, n * n_in}, n, {y, n * n_out}, ws_);
    for (const auto& o : m_->outputs) {
      if (o.transform != OutputDef::Transform::Softmax) continue;
      for (std::size_t r = 0; r < n; ++r) {
        float* v = y + r * n_out + o.offset;
        const float mx = *std::max_element(v, v + o.size);
        float sum = 0;
        for (std::size_t k = 0; k < o.size; ++k) sum += (v[k] = std::exp(v[k] - mx));
        for (std::size_t k = 0; k < o.size; ++k) v[k] /= sum;
      }
    }
    done += n;
  }
}

}  // namespace fullback::dnn
