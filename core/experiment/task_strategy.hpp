#pragma once
// How a learner meets its tasks. The protocol (run_protocol) asks a run's strategy whether
// task j starts from a fresh agent and lets it train the task; everything else — evaluation,
// consolidation, checkpoints — is the protocol's. A method's table entry names its strategy:
// the sequential learner, or one of the two references (docs/methods.md).
#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

#include "core/env/regime_stream.hpp"
#include "core/experiment/protocol.hpp"
#include "core/rl/learner.hpp"

namespace otec {

class TaskStrategy {
 public:
  using AfterRollout = std::function<void(long)>;  // called with the env steps of the task so far
  virtual ~TaskStrategy() = default;
  // Whether task j starts from a fresh agent (the run's seed) instead of the one before.
  virtual bool fresh_agent(std::size_t /*task*/) const { return false; }
  // Trains `agent` on task j of the run, one update at a time; `done` > 0: that many of the task's
  // steps are trained already (a run resumed within the task), and training goes on from there.
  virtual void train_task(Learner& agent, std::size_t task, RegimeStream& stream, MethodHooks* hooks,
                          const AfterRollout& after_rollout, long done) = 0;
  // Whether the regime stream holds the run's position, which a checkpoint then keeps; a
  // strategy with environments of its own rebuilds them on resume from the tasks done.
  virtual bool uses_stream() const { return true; }
};

// Builds a run's strategy; `tasks_done` tasks of `tasks` are already trained (a resumed run).
using TaskStrategyFactory = std::unique_ptr<TaskStrategy> (*)(const Config& config, const ExperimentData& data,
                                                              const std::vector<std::size_t>& tasks,
                                                              std::size_t tasks_done);

// The paper's protocol: one agent carried from task to task on the regime stream.
std::unique_ptr<TaskStrategy> sequential_tasks(const Config& config, const ExperimentData& data,
                                               const std::vector<std::size_t>& tasks, std::size_t tasks_done);
// The single-task reference: the sequential stream, with a fresh agent for every task.
std::unique_ptr<TaskStrategy> single_task_reference(const Config& config, const ExperimentData& data,
                                                    const std::vector<std::size_t>& tasks, std::size_t tasks_done);
// The multitask reference: one agent whose rollouts visit every regime in turn.
std::unique_ptr<TaskStrategy> multitask_reference(const Config& config, const ExperimentData& data,
                                                  const std::vector<std::size_t>& tasks, std::size_t tasks_done);

}  // namespace otec
