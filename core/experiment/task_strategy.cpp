#include "core/experiment/task_strategy.hpp"

namespace otec {
namespace {

class SequentialTasks : public TaskStrategy {
 public:
  explicit SequentialTasks(long timesteps_per_task) : timesteps_per_task_(timesteps_per_task) {}
  void train_task(Learner& agent, std::size_t task, RegimeStream& stream, MethodHooks* hooks,
                  const AfterRollout& after_rollout, long done) override {
    if (done == 0) {
      agent.train_task(stream, timesteps_per_task_, hooks, after_rollout, stream.begin_task(task));
      return;
    }
    // The stream and the agent's cursor were restored where the checkpoint stood.
    agent.train_task(
        stream, timesteps_per_task_ - done, hooks, [&](long steps) { after_rollout(done + steps); }, false);
  }

 private:
  long timesteps_per_task_;
};

class SingleTaskReference : public SequentialTasks {
 public:
  using SequentialTasks::SequentialTasks;
  bool fresh_agent(std::size_t task) const override { return task > 0; }
};

// One environment per task, visited in turn (T1, T2, …, TK, T1, …) for one update's steps each,
// each episode continuing where it stood; task j is the j-th K-th of the updates, as many as a
// sequential task has.
class RoundRobin : public TaskStrategy {
 public:
  RoundRobin(const Config& config, const ExperimentData& data, const std::vector<std::size_t>& tasks,
             std::size_t tasks_done)
      : n_steps_(config.ppo.n_steps),  // PPO's rollout: the multitask reference is PPO's
        rollouts_per_task_((config.experiment.timesteps_per_task + n_steps_ - 1) / n_steps_) {
    const auto count = static_cast<long>(tasks.size());
    const long done = static_cast<long>(tasks_done) * rollouts_per_task_;
    envs_.reserve(tasks.size());
    for (std::size_t k = 0; k < tasks.size(); ++k) {
      envs_.emplace_back(data.train[tasks[k]], config.env);
      // An episode is one pass over the split: after m steps it stands at m mod length.
      const long visits = done / count + (static_cast<long>(k) < done % count ? 1 : 0);
      const Eigen::Index position = (visits * n_steps_) % envs_[k].length();
      cursors_.push_back({envs_[k].seek(position), position == 0});
    }
  }

  void train_task(Learner& agent, std::size_t task, RegimeStream& /*stream*/, MethodHooks* hooks,
                  const AfterRollout& after_rollout, long /*done*/) override {
    // Never resumed within a task: uses_stream() is false, so the protocol keeps no checkpoint there.
    for (long r = 0; r < rollouts_per_task_; ++r) {
      const auto k = static_cast<std::size_t>((static_cast<long>(task) * rollouts_per_task_ + r) %
                                              static_cast<long>(envs_.size()));
      agent.set_cursor(cursors_[k]);
      // One rollout and its update, the episode going on where it stood.
      agent.train_task(envs_[k], n_steps_, hooks, nullptr, false);
      cursors_[k] = agent.cursor();
      after_rollout((r + 1) * n_steps_);
    }
  }
  bool uses_stream() const override { return false; }

 private:
  long n_steps_, rollouts_per_task_;
  std::vector<OtecEnv> envs_;
  std::vector<EnvCursor> cursors_;
};

}  // namespace

std::unique_ptr<TaskStrategy> sequential_tasks(const Config& config, const ExperimentData& /*data*/,
                                               const std::vector<std::size_t>& /*tasks*/, std::size_t /*tasks_done*/) {
  return std::make_unique<SequentialTasks>(config.experiment.timesteps_per_task);
}

std::unique_ptr<TaskStrategy> single_task_reference(const Config& config, const ExperimentData& /*data*/,
                                                    const std::vector<std::size_t>& /*tasks*/,
                                                    std::size_t /*tasks_done*/) {
  return std::make_unique<SingleTaskReference>(config.experiment.timesteps_per_task);
}

std::unique_ptr<TaskStrategy> multitask_reference(const Config& config, const ExperimentData& data,
                                                  const std::vector<std::size_t>& tasks, std::size_t tasks_done) {
  return std::make_unique<RoundRobin>(config, data, tasks, tasks_done);
}

}  // namespace otec
