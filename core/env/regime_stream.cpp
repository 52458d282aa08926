#include "core/env/regime_stream.hpp"

#include <sstream>
#include <stdexcept>

namespace otec {

RegimeStream::RegimeStream(const std::vector<RegimeSplit>& splits, const EnvConfig& config, StreamPlan plan, Rng mixing)
    : splits_(splits), plan_(std::move(plan)), mixing_(mixing), cursor_(splits.size(), 0) {
  envs_.reserve(splits.size());
  for (const auto& split : splits) envs_.emplace_back(split, config);
  if (plan_.tasks.empty() || plan_.steps_per_task < 1) throw std::invalid_argument("RegimeStream: an empty plan");
}

bool RegimeStream::begin_task(std::size_t task) {
  if (plan_.transition_steps > 0 && task > 0) return false;
  task_ = task;
  restart_ = static_cast<long>(plan_.tasks[task]);
  return true;
}

double RegimeStream::next_regime_probability(long step) const {
  const long t = plan_.transition_steps;
  const long n = plan_.steps_per_task;
  const auto task = static_cast<std::size_t>(step / n);
  if (t == 0 || task + 1 >= plan_.tasks.size()) return 0.0;
  const long into_ramp = step - static_cast<long>(task) * n - (n - t);
  // Steps 1..t of the ramp: t/(t+1) at its last step, so the next task's first step (1) follows on.
  return into_ramp < 0 ? 0.0 : static_cast<double>(into_ramp + 1) / static_cast<double>(t + 1);
}

std::size_t RegimeStream::draw_regime() {
  // Abrupt: the task's regime until the next begin_task, so the observation after a task's
  // last step is still that regime's next sample (what SB3's bootstrap at the rollout end sees).
  if (plan_.transition_steps == 0) return plan_.tasks[task_];
  const auto task = std::min(static_cast<std::size_t>(step_ / plan_.steps_per_task), plan_.tasks.size() - 1);
  const double p = next_regime_probability(step_);
  if (p > 0.0 && mixing_.uniform() < p) return plan_.tasks[task + 1];
  return plan_.tasks[task];
}

const float* RegimeStream::reset() {
  if (restart_ >= 0) cursor_[static_cast<std::size_t>(restart_)] = 0;
  restart_ = -1;
  current_ = draw_regime();
  return observation();
}

const float* RegimeStream::observation() const { return splits_[current_].observations.col(cursor_[current_]).data(); }

StepResult RegimeStream::step(const float* action) {
  const std::size_t regime = current_;
  const long sample = cursor_[regime];
  OtecEnv& env = envs_[regime];
  env.seek(sample);
  StepResult result = env.step(action);
  log_.push_back({static_cast<std::uint32_t>(regime), static_cast<std::uint32_t>(sample), result.reward});
  ++step_;
  if (result.truncated) {
    restart_ = static_cast<long>(regime);  // the observation stays the last sample's, as OtecEnv's
    return result;
  }
  cursor_[regime] = sample + 1;
  current_ = draw_regime();
  result.observation = observation();
  return result;
}

std::string RegimeStream::state() const {
  std::ostringstream out;
  out << step_ << ' ' << task_ << ' ' << current_ << ' ' << restart_ << ' ' << cursor_.size();
  for (long c : cursor_) out << ' ' << c;
  out << ' ' << mixing_.state();
  return out.str();
}

void RegimeStream::restore(const std::string& text) {
  std::istringstream in(text);
  long step = 0, restart = -1;
  std::size_t task = 0, current = 0, regimes = 0;
  if (!(in >> step >> task >> current >> restart >> regimes) || regimes != cursor_.size() || current >= regimes ||
      task >= plan_.tasks.size()) {
    throw std::invalid_argument("not a stream state of " + std::to_string(cursor_.size()) + " regimes");
  }
  std::vector<long> cursor(regimes);
  for (std::size_t k = 0; k < regimes; ++k) {
    if (!(in >> cursor[k]) || cursor[k] < 0 || cursor[k] >= splits_[k].length()) {
      throw std::invalid_argument("stream state: a cursor outside its regime's split");
    }
  }
  std::string rest;
  std::getline(in >> std::ws, rest);
  if (!mixing_.set_state(rest)) throw std::invalid_argument("stream state: damaged random-generator state");
  step_ = step, task_ = task, current_ = current, restart_ = restart, cursor_ = std::move(cursor);
}

}  // namespace otec
