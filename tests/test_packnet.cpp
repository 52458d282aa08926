// PackNet: the masks share the actor's weights out without overlap, a task's weights stay
// bit-identical through later tasks, and evaluating task k with its mask gives R[k][k] again.
#include <catch2/catch.hpp>

#include "core/cl/packnet.hpp"
#include "core/experiment/method_table.hpp"
#include "core/experiment/protocol.hpp"
#include "core/experiment/sweep.hpp"
#include "core/rl/sac_network.hpp"

namespace {
constexpr int kActionSize = 3;  // the paper's plant: f, p, τ
}  // namespace

using namespace otec;

namespace {

const std::string kSmoke = std::string(OTEC_SOURCE_DIR) + "/configs/smoke.yaml";

// A four-task run of PackNet on PPO or SAC (its schedule shrunk to the run's steps).
struct PackedRun {
  Config config =
      load_config(kSmoke, {"experiment.timesteps_per_task=256", "packnet.retrain_fraction=0.25", "sac.start_steps=20",
                           "sac.update_after=10", "sac.update_every=8", "sac.batch_size=8"});
  ExperimentData data = prepare_experiment(config);
  std::vector<Eigen::VectorXf> parameters;  // after each task
  std::unique_ptr<MethodHooks> method;
  RunResult result;
  MlpShape actor{1, {}, 1, Activation::tanh};  // the learner's actor: the weights PackNet shares out
  explicit PackedRun(const std::string& name) {
    const std::unique_ptr<Learner> learner = make_learner(method_info(name).learner, 4, kActionSize, config, 7);
    actor = visit_network(learner->policy_view(), [](const auto& n) { return n.actor().shape(); });
    const RunSpec spec{name, 0, 7};
    method = make_method_hooks(spec, config);
    RunObserver observer;
    observer.task_done = [this](const TaskSnapshot& s) { parameters.push_back(s.agent.parameters()); };
    result = run_protocol(config, data, spec, {0, 1, 2, 3}, method.get(), observer);
  }
  const PackNet& packnet() const { return dynamic_cast<const PackNet&>(*method); }
};

}  // namespace

TEST_CASE("PackNet's masks are disjoint and share the actor's weights out task by task", "[cl][packnet]") {
  const PackedRun run("ppo_packnet");
  REQUIRE(run.result.status == RunStatus::complete);
  const Eigen::VectorXf& owner = run.packnet().owner();
  const ActorCritic<float> net(4, run.config.network, kActionSize);
  for (const DenseLayer& layer : run.actor.layers()) {
    std::vector<long> kept(5, 0);
    for (Eigen::Index i = 0; i < layer.out * layer.in; ++i) {
      const float o = owner[layer.weight_offset + i];
      REQUIRE(o == std::floor(o));  // one task per weight: the masks cannot overlap
      REQUIRE(o >= 1);              // the last task keeps whatever was left
      REQUIRE(o <= 4);
      ++kept[static_cast<std::size_t>(o)];
    }
    for (Eigen::Index i = 0; i < layer.out; ++i) CHECK(owner[layer.bias_offset + i] == 1);  // the first task's
    // Equal shares in every layer: task t keeps 1/(4 − t) of the layer's weights free then.
    long free = layer.out * layer.in;
    for (std::size_t t = 1; t <= 3; ++t) {
      CHECK(kept[t] == free / static_cast<long>(5 - t));
      free -= kept[t];
    }
    CHECK(kept[4] == free);
  }
  // log σ and the critic are nobody's.
  CHECK(owner.segment(net.log_std_offset(), kActionSize).isZero());
  CHECK(owner.tail(owner.size() - net.critic_offset()).isZero());
}

TEST_CASE("PackNet keeps each task's weights bit-identical and its mask reproduces R[k][k], on PPO and SAC",
          "[cl][packnet]") {
  const std::string method = GENERATE(as<std::string>{}, "ppo_packnet", "sac_packnet");
  INFO(method);
  const PackedRun run(method);
  REQUIRE(run.result.status == RunStatus::complete);
  const Eigen::VectorXf& owner = run.packnet().owner();
  const Eigen::VectorXf& last = run.parameters.back();
  for (std::size_t t = 0; t < 3; ++t) {
    INFO("after task " << t + 1);
    Eigen::Index frozen = 0, zero = 0;
    for (const DenseLayer& layer : run.actor.layers()) {
      for (Eigen::Index i = layer.weight_offset; i < layer.weight_offset + layer.out * layer.in; ++i) {
        if (owner[i] <= static_cast<float>(t + 1)) {
          ++frozen;
          CHECK(run.parameters[t][i] == last[i]);  // bit for bit
        } else {
          zero += run.parameters[t][i] == 0.0F ? 1 : 0;  // pruned: free for the later tasks, zero until then
        }
      }
    }
    CHECK(frozen > 0);
    CHECK(zero > 0);
  }
  // With its own mask each task is evaluated as it ended: R[last][k] = R[k][k] exactly.
  const auto& r = run.result.rewards;
  for (std::size_t k = 0; k < 4; ++k) {
    INFO("task " << k + 1);
    CHECK(r[3][k] == r[k][k]);
    for (std::size_t j = k; j < 4; ++j) CHECK(r[j][k] == r[k][k]);
  }
  // The mask of task 1 zeroes every weight the later tasks kept.
  const Eigen::VectorXf first = run.packnet().task_parameters(0, last);
  for (const DenseLayer& layer : run.actor.layers()) {
    for (Eigen::Index i = layer.weight_offset; i < layer.weight_offset + layer.out * layer.in; ++i) {
      CHECK(first[i] == (owner[i] == 1 ? last[i] : 0.0F));
    }
  }
}

TEST_CASE("ppo_packnet needs known task boundaries", "[cl][packnet][config]") {
  CHECK_THROWS_WITH(load_config(kSmoke, {"experiment.methods=[ppo_packnet]", "cl.consolidate=detected"}),
                    Catch::Contains("cl.consolidate"));
  CHECK_THROWS_WITH(load_config(kSmoke, {"packnet.retrain_fraction=1"}), Catch::Contains("packnet.retrain_fraction"));
}
