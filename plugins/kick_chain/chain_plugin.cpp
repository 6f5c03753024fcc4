// kick plugin "chain" (fullback-kick-chain.so): best-first search over action chains of the
// ball holder (pass / dribble / hold / shoot, depth >= 2 on a predicted state with advancing
// opponents), then the chain's first action through the SDK skills. See docs/kick_chain.md.
#include <fullback/kick_chain/chain_config.h>
#include <fullback/kick_chain/chain_search.h>
#include <fullback/kick_chain/execute.h>
#include <fullback/sdk/plugin.h>

namespace {

using namespace fullback;

class ChainKick final : public KickBehaviour {
 public:
  static constexpr const auto& kParams = kick_chain::kChainParamSpecs;

  ChainKick(const PluginContext&, const Params& p) : planner_(kick_chain::ChainConfig::from_params(p)) {}

  KickDecision decide(const WorldView& w, Actions& act) override {
    if (!planner_.plan(w)) return kick_chain::execute(planner_.scene(), nullptr, w, act);
    return kick_chain::execute(planner_.scene(), planner_.search().first_action(), w, act);
  }

 private:
  kick_chain::ChainPlanner planner_;
};

}  // namespace

FULLBACK_PLUGIN(kick, "chain", ChainKick)
