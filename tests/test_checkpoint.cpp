// Checkpoints: write → read gives back every field; evaluating the read one gives the same
// rewards; another format version or a damaged file fails cleanly.
#include <catch2/catch.hpp>
#include <cstring>

#include "core/cl/quadratic_penalty.hpp"
#include "core/common/errors.hpp"
#include "core/experiment/checkpoint_eval.hpp"
#include "core/experiment/sweep.hpp"
#include "tests/synthetic_netcdf.hpp"

using namespace otec;
using otec::test::TempDir;

TEST_CASE("checkpoint write → read → evaluate is identical", "[experiment][checkpoint]") {
  TempDir dir;
  const Config config = load_config(std::string(OTEC_SOURCE_DIR) + "/configs/smoke.yaml", {"ewc.fisher=separate"});
  const ExperimentData data = prepare_experiment(config);
  std::vector<Checkpoint> written;
  std::vector<std::vector<double>> rewards;
  RunObserver observer;
  const std::string yaml = resolved_config_yaml(config);
  observer.task_done = [&](const TaskSnapshot& t) {
    written.push_back(make_checkpoint(t, data, yaml));
    rewards.push_back(t.rewards);
  };
  const RunSpec spec{"ppo_ewc", 300, 5};
  const auto ewc = make_method_hooks(spec, config);
  run_protocol(config, data, spec, {0, 1, 2}, ewc.get(), observer);
  REQUIRE(written.size() == 3);
  CheckpointWriter writer(dir.path());
  for (const auto& c : written) writer.write(c);

  const Checkpoint& original = written[2];
  const Checkpoint back = read_checkpoint(dir.path() / "ppo_ewc_l300_s5" / "after_T3.nc");
  CHECK(back.method == "ppo_ewc");
  CHECK(back.lambda == 300);
  CHECK(back.seed == 5);
  CHECK(back.task_index == 2);
  CHECK(back.trained_through == "T3");
  CHECK(back.network.hidden == original.network.hidden);
  CHECK(back.parameters == original.parameters);
  CHECK(back.learner == LearnerKind::ppo);
  CHECK(state_vector(back.learner_state, "adam_m") == state_vector(original.learner_state, "adam_m"));
  CHECK(state_vector(back.learner_state, "adam_v") == state_vector(original.learner_state, "adam_v"));
  CHECK(state_integer(back.learner_state, "adam_step") == state_integer(original.learner_state, "adam_step"));
  CHECK(state_integer(back.learner_state, "adam_step") > 0);
  // separate: a Fisher and an anchor per task, then where the task sample's stream stands
  // (between tasks it keeps no columns).
  REQUIRE(back.method_state.size() == 2 * 3 + 1);
  for (std::size_t i = 0; i < back.method_state.size(); ++i) {
    CHECK(back.method_state[i].name == (i == 6 ? "ewc_sample_layout" : i % 2 == 0 ? "ewc_fisher" : "ewc_anchor"));
    CHECK(back.method_state[i].values == original.method_state[i].values);
    CHECK(back.method_state[i].counts == original.method_state[i].counts);
  }
  CHECK(back.regime_names == std::vector<std::string>{"T1", "T2", "T3", "T4"});
  CHECK(back.standardization[1].mean == data.regimes[1].standardization.mean);
  CHECK(state_generator(back.learner_state, "action") == state_generator(original.learner_state, "action"));
  CHECK(state_generator(back.learner_state, "fisher") == state_generator(original.learner_state, "fisher"));
  CHECK(back.config_yaml == yaml);
  CHECK(load_config_text(back.config_yaml, "stored").ppo.n_steps == config.ppo.n_steps);
  CHECK(evaluate_checkpoint(back, config, data, "test") == rewards[2]);
  // The run so far, for --resume.
  CHECK(back.task_order == std::vector<std::string>{"T1", "T2", "T3"});
  CHECK(back.history.rewards == rewards);
  CHECK(back.history.run_steps == original.history.run_steps);
  CHECK(back.history.run_steps == 3 * 64);
  CHECK(back.history.last_eval == original.history.last_eval);
  REQUIRE(back.history.curve.size() == original.history.curve.size());
  REQUIRE_FALSE(back.history.curve.empty());
  for (std::size_t p = 0; p < back.history.curve.size(); ++p) {
    CHECK(back.history.curve[p].task == original.history.curve[p].task);
    CHECK(back.history.curve[p].step == original.history.curve[p].step);
    CHECK(back.history.curve[p].rewards == original.history.curve[p].rewards);
  }

  const auto last = load_checkpoints(dir.path(), false);
  REQUIRE(last.size() == 1);
  CHECK(last[0].trained_through == "T3");
  CHECK(load_checkpoints(dir.path(), true).size() == 3);
}

TEST_CASE("checkpoints of another format version, shape or a damaged file are input errors",
          "[experiment][checkpoint]") {
  TempDir dir;
  const Config config = load_config(std::string(OTEC_SOURCE_DIR) + "/configs/smoke.yaml");
  const ExperimentData data = prepare_experiment(config);
  Checkpoint c;
  RunObserver observer;
  observer.task_done = [&](const TaskSnapshot& t) { c = make_checkpoint(t, data, "name: x\n"); };
  run_protocol(config, data, {"ppo", 0, 1}, {0}, nullptr, observer);

  c.format_version = 99;
  write_checkpoint(dir.file("v99.nc"), c);
  CHECK_THROWS_MATCHES(
      read_checkpoint(dir.file("v99.nc")), InputError,
      Catch::Message(dir.file("v99.nc") +
                     ": checkpoint format version 99 is not supported (this otec-crl reads version 2)"));
  c.format_version = kCheckpointFormatVersion;
  write_checkpoint(dir.file("ok.nc"), c);
  Config other = config;
  other.network.hidden = {32};
  CHECK_THROWS_WITH(evaluate_checkpoint(read_checkpoint(dir.file("ok.nc")), other, data, "ok.nc"),
                    Catch::Contains("checkpoint network 16x16 relu does not match the config's network 32 relu"));
  otec::test::write_text(dir.file("junk.nc"), "not a checkpoint");
  CHECK_THROWS_AS(read_checkpoint(dir.file("junk.nc")), InputError);
  otec::test::SyntheticSst sst;
  sst.path = dir.file("sst.nc");
  sst.lat = {0};
  sst.lon = {0};
  sst.time = {0};
  otec::test::write_synthetic_sst(sst);
  CHECK_THROWS_WITH(read_checkpoint(sst.path), Catch::Contains("not a readable otec-crl checkpoint"));
}

TEST_CASE("a method's counts stay integers in a checkpoint, exact past a float's 2^24", "[experiment][checkpoint]") {
  TempDir dir;
  const Config config = load_config(std::string(OTEC_SOURCE_DIR) + "/configs/smoke.yaml");
  const ExperimentData data = prepare_experiment(config);
  Checkpoint written;
  RunObserver observer;
  observer.task_done = [&](const TaskSnapshot& t) { written = make_checkpoint(t, data, resolved_config_yaml(config)); };
  const RunSpec spec{"ppo_packnet", 0, 5};
  const auto packnet = make_method_hooks(spec, config);
  run_protocol(config, data, spec, {0}, packnet.get(), observer);
  // A task's env steps beyond what a float holds exactly (2²⁴ + 1 is the first it cannot).
  constexpr std::int64_t kSteps = (std::int64_t{1} << 24) + 1;
  for (NamedVector& v : written.method_state) {
    if (v.name == "packnet_layout") v.counts[1] = kSteps;
  }
  CheckpointWriter(dir.path()).write(written);
  const Checkpoint back = read_checkpoint(dir.path() / "ppo_packnet_l0_s5" / "after_T1.nc");
  REQUIRE(back.method_state.size() == written.method_state.size());
  CHECK(state_counts(back.method_state, "packnet_layout") == state_counts(written.method_state, "packnet_layout"));
  CHECK(state_counts(back.method_state, "packnet_layout")[1] == kSteps);
  const auto restored = make_method_hooks(spec, config);
  restored->restore(back.method_state);
  CHECK(state_counts(restored->state(), "packnet_layout")[1] == kSteps);
}
