#include "core/cl/l2_init.hpp"

namespace otec {

void L2Init::start_task(const TaskStart& task) {
  // The first task starts from θ₀; a resumed run has its anchor back from the checkpoint.
  if (anchor().size() > 0) return;
  consolidate(Eigen::VectorXf::Ones(regularized_count(task.network, config_.regularize_critic)), task.parameters,
              Combine::replace);
}

}  // namespace otec
