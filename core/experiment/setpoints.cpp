#include "core/experiment/setpoints.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/errors.hpp"
#include "core/common/format.hpp"

namespace otec {

std::vector<Measurement> point_windows(const std::vector<double>& warm, const std::vector<double>& cold,
                                       int time_steps) {
  std::vector<Measurement> out;
  const auto width = static_cast<std::size_t>(std::max(time_steps, 1));
  for (std::size_t t = width - 1; t < warm.size(); ++t) {
    // The same sums, in the same order, as a training window's (core/sst/regime.cpp).
    const auto first = warm.begin() + static_cast<std::ptrdiff_t>(t + 1 - width);
    const auto last = warm.begin() + static_cast<std::ptrdiff_t>(t + 1);
    double sum = 0.0;
    for (auto it = first; it != last; ++it) sum += *it;
    const double mean = sum / static_cast<double>(width);
    double squares = 0.0;
    for (auto it = first; it != last; ++it) squares += (*it - mean) * (*it - mean);
    out.push_back({{mean, std::sqrt(squares / static_cast<double>(width)), *std::min_element(first, last),
                    *std::max_element(first, last)},
                   cold[t]});
  }
  return out;
}

namespace {

std::size_t regime_index(const Checkpoint& checkpoint, const std::string& regime) {
  const auto at = std::find(checkpoint.regime_names.begin(), checkpoint.regime_names.end(), regime);
  if (at == checkpoint.regime_names.end()) {
    throw InputError("--regime " + regime +
                     ": not a regime of the checkpoint (have: " + join(checkpoint.regime_names, ", ") + ")");
  }
  return static_cast<std::size_t>(at - checkpoint.regime_names.begin());
}

}  // namespace

PolicySetpoints::PolicySetpoints(const Checkpoint& checkpoint, const Config& config, const std::string& regime)
    : config_(config),
      plant_(plant_of(config.env)),
      cold_feature_(checkpoint.observation_size > static_cast<int>(kFeatureCount)),
      agent_(checkpoint.observation_size, checkpoint.action_size, checkpoint.network, config.ppo,
             static_cast<std::uint64_t>(checkpoint.seed)) {
  const std::size_t index = regime_index(checkpoint, regime);
  // A regime whose samples are the rows, standardized as the checkpoint's regime was, so
  // make_split builds the observations exactly as for training and evaluation.
  site_.config.name = regime;
  for (const auto& r : config.pipeline.regimes) {
    if (r.name == regime) site_.config = r;
  }
  site_.standardization = checkpoint.standardization[index];
  agent_.parameters() = checkpoint.parameters;
}

std::vector<Setpoint> PolicySetpoints::operator()(const std::vector<Measurement>& rows) const {
  Regime site = site_;
  for (const Measurement& m : rows) {
    Sample s;
    s.raw = m.sst;
    s.cold = m.cold;
    s.warm = std::isnan(m.warm) ? m.sst[0] : m.warm;
    s.dt_hat = (m.sst[0] - m.cold) / config_.pipeline.features.delta_t_scale;
    site.eval.push_back(s);
  }
  const RegimeSplit split = make_split(site, Split::eval, cold_feature_);
  const Eigen::MatrixXf actions = agent_.deterministic_actions(split.observations);
  std::vector<Setpoint> out;
  out.reserve(rows.size());
  for (std::size_t t = 0; t < rows.size(); ++t) {
    Setpoint p;
    p.controls = controls_of(actions.col(static_cast<Eigen::Index>(t)).data(), config_.env);
    p.reward = plant_.evaluate(config_.env, split.conditions(t), p.controls, split.reward, &p.plant);
    out.push_back(p);
  }
  return out;
}

}  // namespace otec
