// Strict loading: each broken file is refused with its name, the line and what was expected
// (CppDNN accepts every one of these silently).
#include <gtest/gtest.h>

#include <fullback/dnn/model.h>

#include "test_data.h"

namespace {

using namespace fullback::dnn;
using fullback::dnn::test::data;
using fullback::dnn::test::read_text;

// The error message parse_model gives for `text`, or "" when it loads.
std::string error_of(const std::string& text, const LoadOptions& opt = {}) {
  try {
    parse_model(text, "bad.txt", opt);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

std::string replace_once(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

// Our format: the v1 copy of CppDNN's example (layers on lines 9, 19 and 26, its output on 31).
const std::string& v1() {
  static const std::string text = read_text(data("simple_5x8x5x2.v1.txt"));
  return text;
}

TEST(V1Loading, TheGoodFileLoads) { EXPECT_EQ(error_of(v1()), ""); }

TEST(V1Loading, TruncatedFile) {
  const std::string cut = v1().substr(0, v1().find("layer relu 5 8") + 40);  // inside layer 1's weights
  EXPECT_EQ(error_of(cut), "bad.txt:20: file ends inside the weights of layer 1: expected 40 values, found 3 (truncated?)");
  const std::string no_end = v1().substr(0, v1().find("end"));
  EXPECT_EQ(error_of(no_end), "bad.txt:32: file ends where 'end' was expected (truncated?)");
}

TEST(V1Loading, LayerInputsMustBeThePreviousOutputs) {
  EXPECT_EQ(error_of(replace_once(v1(), "layer relu 5 8", "layer relu 5 7")),
            "bad.txt:19: layer 1 has 7 inputs, expected 8 (the outputs of layer 0)");
  EXPECT_EQ(error_of(replace_once(v1(), "layer linear 8 5", "layer linear 8 6")),
            "bad.txt:9: layer 0 has 6 inputs, expected 5 (the 'inputs' line)");
}

TEST(V1Loading, UnknownActivation) {
  EXPECT_EQ(error_of(replace_once(v1(), "layer relu", "layer swish")),
            "bad.txt:19: unknown activation 'swish' (expected linear, relu, elu, selu, tanh, sigmoid or softmax)");
}

TEST(V1Loading, NanAndInfWeights) {
  EXPECT_EQ(error_of(replace_once(v1(), "0.4241165", "nan")),
            "bad.txt:20: the weights of layer 1 value 0 is 'nan', expected a finite number");
  EXPECT_EQ(error_of(replace_once(v1(), "0.36665833", "-inf")),
            "bad.txt:20: the weights of layer 1 value 1 is '-inf', expected a finite number");
  EXPECT_EQ(error_of(replace_once(v1(), "0.36665833", "1e99")),
            "bad.txt:20: the weights of layer 1 value 1 is '1e99', expected a finite number");
  EXPECT_EQ(error_of(replace_once(v1(), "normalize 0 0", "normalize 0 nan")),
            "bad.txt:7: the normalize shifts value 1 is 'nan', expected a finite number");
  EXPECT_EQ(error_of(replace_once(v1(), "0.36665833", "0.3x")),
            "bad.txt:20: expected the weights of layer 1 value 1 (a number), found '0.3x'");
}

TEST(V1Loading, SchemaHashMustMatchTheBuilds) {
  const std::string hashed = replace_once(v1(), "schema none", "schema 00ff00ff00ff00ff");
  LoadOptions opt;
  opt.expected_schema = 0x1234567890abcdefULL;
  EXPECT_EQ(error_of(hashed, opt),
            "bad.txt:3: schema 00ff00ff00ff00ff does not match the feature schema of this build, expected 1234567890abcdef "
            "(the network was trained on other features)");
  opt.expected_schema = 0x00ff00ff00ff00ffULL;
  EXPECT_EQ(error_of(hashed, opt), "");
  EXPECT_EQ(parse_model(hashed, "ok.txt").schema_hash, 0x00ff00ff00ff00ffULL);
  opt.require_schema = true;
  EXPECT_EQ(error_of(v1(), opt), "bad.txt:3: schema none, expected a dataset feature schema hash (00ff00ff00ff00ff)");
  EXPECT_EQ(error_of(replace_once(v1(), "schema none", "schema 00FF")),
            "bad.txt:3: schema '00FF' is not 16 lowercase hex digits or 'none'");
}

TEST(V1Loading, TrailingGarbage) {
  EXPECT_EQ(error_of(v1() + "\n\n0.5\n"), "bad.txt:35: unexpected '0.5' after 'end' (expected nothing more)");
  EXPECT_EQ(error_of(v1() + "# a comment is fine\n\n"), "");
}

TEST(V1Loading, HeaderAndOutputs) {
  EXPECT_EQ(error_of(replace_once(v1(), "fullback-dnn 1", "fullback-dnn 2")),
            "bad.txt:2: format version '2' is not supported (expected 1)");
  EXPECT_EQ(error_of(replace_once(v1(), "sorting none", "sorting by_x")),
            "bad.txt:4: unknown sorting 'by_x' (expected none, x, x_fk, unum, unum_fk, afc, afc_fk, ak, ak_fk, akg or akg_fk)");
  EXPECT_EQ(error_of(replace_once(v1(), "output category identity 0 2", "output category identity 1 2")),
            "bad.txt:31: output 'category' covers values 1..3, expected a non-empty part of the network's 2 outputs");
  EXPECT_EQ(error_of(replace_once(v1(), "left right", "left")),
            "bad.txt:31: output 'category' has 1 labels, expected 2 or none");
  EXPECT_EQ(error_of(replace_once(v1(), "identity 0 2", "logits 0 2")),
            "bad.txt:31: unknown transform 'logits' (expected softmax or identity)");
  EXPECT_EQ(error_of("garbage\n"), "bad.txt:1: expected 'fullback-dnn', found 'garbage'");
  EXPECT_EQ(error_of(""), "bad.txt:1: file ends where 'fullback-dnn' was expected (truncated?)");
}

// CppDNN's format: its example (layer headers on lines 2, 55 and 105; 121 lines).
const std::string& cppdnn() {
  static const std::string text = read_text(data("cppdnn_simple_5x8x5x2.txt"));
  return text;
}

TEST(CppDnnLoading, TheGoodFileLoads) { EXPECT_EQ(error_of(cppdnn()), ""); }

TEST(CppDnnLoading, TruncatedFile) {
  std::string cut = cppdnn().substr(0, cppdnn().find("# B", cppdnn().find("# Layer Number: 2")));
  EXPECT_EQ(error_of(cut), "bad.txt:119: file ends where '# B' (the biases header) was expected (truncated?)");
  cut = cppdnn().substr(0, cppdnn().find("# Layer Number: 1") + 30);
  EXPECT_EQ(error_of(cut), "bad.txt:59: file ends where weight (input 0, unit 0) of layer 1 was expected (truncated?)");
}

TEST(CppDnnLoading, LayerInputsMustBeThePreviousOutputs) {
  EXPECT_EQ(error_of(replace_once(cppdnn(), "\n5 8\n", "\n5 7\n")),
            "bad.txt:57: layer 1 has 7 inputs, expected 8 (the outputs of layer 0)");
}

TEST(CppDnnLoading, UnknownActivation) {
  EXPECT_EQ(error_of(replace_once(cppdnn(), "\nrelu\n", "\nleaky_relu\n")),
            "bad.txt:56: unknown activation 'leaky_relu' (expected linear, relu, elu, selu, tanh, sigmoid or softmax)");
}

TEST(CppDnnLoading, NanAndInfWeights) {
  EXPECT_EQ(error_of(replace_once(cppdnn(), "\n0.4241165\n", "\nnan\n")),
            "bad.txt:59: weight (input 0, unit 0) of layer 1 is 'nan', expected a finite number");
  EXPECT_EQ(error_of(replace_once(cppdnn(), "\n0.4241165\n", "\ninf\n")),
            "bad.txt:59: weight (input 0, unit 0) of layer 1 is 'inf', expected a finite number");
  EXPECT_EQ(error_of(replace_once(cppdnn(), "\n0.4241165\n", "\n0.42 0.1\n")),
            "bad.txt:59: expected weight (input 0, unit 0) of layer 1 (one number on the line), found '0.42 0.1'");
}

TEST(CppDnnLoading, TrailingGarbage) {
  EXPECT_EQ(error_of(cppdnn() + "# Layer Number: 3\n"),
            "bad.txt:122: unexpected '# Layer Number: 3' after the last layer (expected the end of the file)");
  EXPECT_EQ(error_of(cppdnn() + "\n\n"), "");
}

TEST(CppDnnLoading, HasNoSchema) {
  LoadOptions opt;
  opt.require_schema = true;
  EXPECT_EQ(error_of(cppdnn(), opt), "bad.txt:1: a CppDNN file has no feature schema, expected a fullback-dnn file with one");
}

TEST(Loading, MissingFile) {
  try {
    load_model("/nonexistent/net.txt");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/net.txt: cannot open the network file");
  }
}

}  // namespace
