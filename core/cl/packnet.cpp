#include "core/cl/packnet.hpp"

#include <algorithm>
#include <cmath>

#include "core/cl/quadratic_penalty.hpp"
#include "core/common/errors.hpp"
#include "core/rl/sac_network.hpp"

namespace otec {

PackNet::PackNet(const PackNetConfig& config, long steps_per_task)
    : config_(config),
      prune_at_(static_cast<long>(std::floor(static_cast<double>(steps_per_task) * (1.0 - config.retrain_fraction)))) {}

void PackNet::layout(const PolicyView& network, Eigen::Index size) {
  if (owner_.size() != size) owner_ = Eigen::VectorXf::Zero(size);
  if (!weights_.empty()) return;
  // PPO's mean net or SAC's actor (μ and log σ): at the flat vector's start on both learners.
  const MlpShape& actor = visit_network(network, [](const auto& n) -> const MlpShape& { return n.actor().shape(); });
  for (const DenseLayer& layer : actor.layers()) {
    for (Eigen::Index i = 0; i < layer.out * layer.in; ++i) weights_.push_back(layer.weight_offset + i);
    for (Eigen::Index i = 0; i < layer.out; ++i) biases_.push_back(layer.bias_offset + i);
    layer_ends_.push_back(weights_.size());
  }
}

void PackNet::hold(const Eigen::Ref<const Eigen::VectorXf>& parameters) {
  held_.clear();
  const auto current = static_cast<float>(slot_ + 1);
  for (Eigen::Index i : weights_) {
    const float o = owner_[i];
    // Earlier tasks' weights keep their values; after the pruning the free ones stay at zero.
    if ((o > 0.0F && o < current) || (pruned_ && o == 0.0F)) held_.push_back(i);
  }
  if (slot_ > 0) held_.insert(held_.end(), biases_.begin(), biases_.end());
  held_values_.resize(static_cast<Eigen::Index>(held_.size()));
  for (std::size_t k = 0; k < held_.size(); ++k) {
    held_values_[static_cast<Eigen::Index>(k)] = owner_[held_[k]] == 0.0F ? 0.0F : parameters[held_[k]];
  }
}

void PackNet::start_task(const TaskStart& task) {
  layout(task.network, task.parameters.size());
  if (static_cast<std::size_t>(slot_) != task.task) {
    throw RunError("PackNet: task " + std::to_string(task.task + 1) + " starts after " + std::to_string(slot_) +
                   " tasks were packed");
  }
  slots_ = task.tasks;
  steps_ = 0;
  pruned_ = prune_pending_ = false;
  hold(task.parameters);
}

void PackNet::resume(const TaskStart& task) {
  layout(task.network, task.parameters.size());
  slots_ = task.tasks;
  hold(task.parameters);
}

void PackNet::add_gradient(const Eigen::Ref<const Eigen::VectorXf>& /*parameters*/,
                           Eigen::Ref<Eigen::VectorXf> gradient) {
  for (Eigen::Index i : held_) gradient[i] = 0.0F;
}

void PackNet::after_update(const UpdateSeen& update) {
  steps_ += update.env_steps;
  if (!pruned_ && steps_ >= prune_at_) prune_pending_ = true;
}

void PackNet::constrain(Eigen::VectorXf& parameters) {
  if (prune_pending_) prune(parameters);
  for (std::size_t k = 0; k < held_.size(); ++k) parameters[held_[k]] = held_values_[static_cast<Eigen::Index>(k)];
}

void PackNet::prune(Eigen::VectorXf& parameters) {
  const std::size_t left = slots_ > static_cast<std::size_t>(slot_) ? slots_ - static_cast<std::size_t>(slot_) : 1;
  // The largest |θ| (ties: the lower index) are kept: a strict order, so the same bits on any machine.
  const auto larger = [&parameters](Eigen::Index a, Eigen::Index b) {
    const float x = std::abs(parameters[a]), y = std::abs(parameters[b]);
    return x != y ? x > y : a < b;
  };
  const auto current = static_cast<float>(slot_ + 1);
  std::size_t begin = 0;
  for (std::size_t end : layer_ends_) {
    std::vector<Eigen::Index> free;
    for (std::size_t k = begin; k < end; ++k) {
      if (owner_[weights_[k]] == 0.0F) free.push_back(weights_[k]);
    }
    begin = end;
    const std::size_t keep = left <= 1 ? free.size() : free.size() / left;
    std::nth_element(free.begin(), free.begin() + static_cast<std::ptrdiff_t>(keep), free.end(), larger);
    for (std::size_t k = 0; k < free.size(); ++k) {
      if (k < keep) {
        owner_[free[k]] = current;
      } else {
        parameters[free[k]] = 0.0F;
      }
    }
  }
  pruned_ = true;
  prune_pending_ = false;
  hold(parameters);
}

void PackNet::end_task(const TaskEnd& task) {
  if (!pruned_) throw RunError("PackNet: the task ended before its pruning (constrain was not called)");
  if (slot_ == 0) {
    for (Eigen::Index i : biases_) owner_[i] = 1.0F;  // the first task's biases serve every task
  }
  ++slot_;
  pruned_ = false;
  hold(task.parameters);
}

Eigen::VectorXf PackNet::task_parameters(std::size_t slot, const Eigen::VectorXf& parameters) const {
  Eigen::VectorXf masked = parameters;
  if (owner_.size() != parameters.size()) return masked;
  const auto last = static_cast<float>(slot + 1);
  for (Eigen::Index i : weights_) {
    if (owner_[i] == 0.0F || owner_[i] > last) masked[i] = 0.0F;
  }
  return masked;
}

std::vector<NamedVector> PackNet::state() const {
  if (owner_.size() == 0) return {};
  // The tasks packed, and where the task under way stands (a checkpoint within it): its steps so
  // far and whether it is pruned yet.
  return {{"packnet_owner", owner_}, NamedVector::of_counts("packnet_layout", {slot_, steps_, pruned_ ? 1 : 0})};
}

void PackNet::restore(const std::vector<NamedVector>& state) {
  if (state.empty()) return;
  owner_ = state_vector(state, "packnet_owner");
  const std::vector<std::int64_t>& layout = state_counts(state, "packnet_layout");
  // One entry in the checkpoints written before those within a task.
  if (layout.size() != 1 && layout.size() != 3) throw InputError("checkpoint: packnet_layout has the wrong size");
  slot_ = static_cast<int>(layout[0]);
  steps_ = layout.size() == 3 ? static_cast<long>(layout[1]) : 0;
  pruned_ = layout.size() == 3 && layout[2] != 0;
}

}  // namespace otec
