#pragma once
// The training stream of one run under experiment.protocol (docs/experiments.md): the regimes' train
// splits served one env step at a time, task after task. Abrupt protocols (sequential,
// cyclic) switch regime at each task's first step and start its sequence over, as SB3's
// env reset at every learn() does; `gradual` lets the next regime take over during the last
// `transition_steps` of each task, each step drawing its sample from T_{j+1} with a
// probability rising linearly 0 → 1, and never restarts a sequence at a task boundary: every
// regime's samples continue where they stood. The draws come from their own random stream.
#include <cstdint>
#include <string>
#include <vector>

#include "core/common/rng.hpp"
#include "core/env/otec_env.hpp"

namespace otec {

struct StreamPlan {
  std::vector<std::size_t> tasks;  // regime index of each task in training order (cycles expanded)
  long steps_per_task = 0;         // env steps of every task (whole rollouts)
  long transition_steps = 0;       // gradual: the ramp at the end of each task; 0 = abrupt
};

// One env step as the stream served it: which sample of which regime, and its reward.
struct ServedSample {
  std::uint32_t regime = 0;
  std::uint32_t sample = 0;
  double reward = 0.0;
};

class RegimeStream final : public Environment {
 public:
  // `splits`: every regime's train split, by regime index; they must outlive the stream.
  RegimeStream(const std::vector<RegimeSplit>& splits, const EnvConfig& config, StreamPlan plan, Rng mixing);

  // At the start of task j: whether the agent starts a new episode there (abrupt protocols,
  // and the first task of a gradual one), in which case the task's regime starts over.
  bool begin_task(std::size_t task);

  // The env interface PPO's rollouts use (see OtecEnv).
  const float* reset() override;
  StepResult step(const float* action) override;
  const float* observation() const;  // of the sample the next step scores

  // The probability that env step `step` of the run (0-based) serves the next task's regime.
  double next_regime_probability(long step) const;

  // Every step served since the last clear_log(), in order.
  const std::vector<ServedSample>& log() const { return log_; }
  void clear_log() { log_.clear(); }

  long steps() const { return step_; }
  // The stream's position as text (step, cursors, current regime, random state), for
  // checkpoints; restore() throws std::invalid_argument on text that is not one.
  std::string state() const;
  void restore(const std::string& text);

 private:
  std::size_t draw_regime();  // the regime of env step step_

  const std::vector<RegimeSplit>& splits_;
  std::vector<OtecEnv> envs_;  // one per regime
  StreamPlan plan_;
  Rng mixing_;
  long step_ = 0;             // env steps served
  std::size_t task_ = 0;      // abrupt protocols: the task begun last
  std::vector<long> cursor_;  // per regime: its next sample
  std::size_t current_ = 0;   // the regime of the sample the next step scores
  long restart_ = -1;         // a regime whose sequence ran out: starts over at the next reset
  std::vector<ServedSample> log_;
};

}  // namespace otec
