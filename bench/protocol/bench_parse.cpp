// Decoder throughput on recorded player traffic (tests/data/bench/parse_input.txt: 500 see,
// 500 sense_body, 500 fullstate of a helios-base match). Reports messages/s (items) and
// bytes/s per message type. librcsc's anchor on this input: see 189k/s, sense_body 829k/s,
// fullstate 88k/s (one core).
//   bench_parse [--benchmark_...] ; FULLBACK_BENCH_INPUT=<file> overrides the input.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <fullback/protocol/decoder.h>
#include <fullback/protocol/encoder.h>

namespace {

using fullback::protocol::Decoder;
using fullback::protocol::MessageType;

struct Input {
  std::vector<std::string> see, sense_body, fullstate;
};

const Input& input() {
  static const Input in = [] {
    Input r;
    const char* env = std::getenv("FULLBACK_BENCH_INPUT");
    const std::string path = env ? env : std::string(FULLBACK_TEST_DATA_DIR) + "/bench/parse_input.txt";
    std::ifstream f(path, std::ios::binary);
    std::string line;
    while (std::getline(f, line)) {
      if (line.rfind("(see ", 0) == 0) r.see.push_back(line);
      else if (line.rfind("(sense_body ", 0) == 0) r.sense_body.push_back(line);
      else if (line.rfind("(fullstate ", 0) == 0) r.fullstate.push_back(line);
    }
    return r;
  }();
  return in;
}

void run(benchmark::State& state, const std::vector<std::string>& msgs, MessageType expected) {
  if (msgs.empty()) {
    state.SkipWithError("no input messages (tests/data/bench/parse_input.txt)");
    return;
  }
  Decoder dec;
  std::size_t bytes_per_pass = 0;
  for (const std::string& m : msgs) {
    if (dec.decode(m) != expected) {
      state.SkipWithError("input message does not decode");
      return;
    }
    bytes_per_pass += m.size();
  }
  std::int64_t passes = 0;
  for (auto _ : state) {
    for (const std::string& m : msgs) benchmark::DoNotOptimize(dec.decode(m));
    benchmark::ClobberMemory();
    ++passes;
  }
  state.SetItemsProcessed(passes * static_cast<std::int64_t>(msgs.size()));
  state.SetBytesProcessed(passes * static_cast<std::int64_t>(bytes_per_pass));
}

void BM_DecodeSee(benchmark::State& s) { run(s, input().see, MessageType::See); }
void BM_DecodeSenseBody(benchmark::State& s) { run(s, input().sense_body, MessageType::SenseBody); }
void BM_DecodeFullstate(benchmark::State& s) { run(s, input().fullstate, MessageType::Fullstate); }

void BM_EncodeCommands(benchmark::State& state) {
  fullback::CommandSet c;
  c.body = fullback::Dash{73.442, -12};
  c.turn_neck = fullback::TurnNeck{-11};
  c.attention = fullback::AttentionTo{true, 5};
  c.say = fullback::Say{fullback::FixedText<128>("R-e7ytG>Pf")};
  std::array<char, 512> buf{};
  std::int64_t bytes = 0;
  for (auto _ : state) {
    const auto r = fullback::protocol::encode_commands(c, fullback::protocol::CommandLimits{}, buf, true);
    benchmark::DoNotOptimize(buf.data());
    bytes += static_cast<std::int64_t>(r.size);
  }
  state.SetItemsProcessed(state.iterations());
  state.SetBytesProcessed(bytes);
}

BENCHMARK(BM_DecodeSee);
BENCHMARK(BM_DecodeSenseBody);
BENCHMARK(BM_DecodeFullstate);
BENCHMARK(BM_EncodeCommands);

}  // namespace

BENCHMARK_MAIN();
