#include "core/cl/l2.hpp"

namespace otec {

void L2::end_task(const TaskEnd& task) {
  consolidate(Eigen::VectorXf::Ones(regularized_count(task.network, config_.regularize_critic)), task.parameters,
              config_.combine == "replace" ? Combine::replace : Combine::add);
}

}  // namespace otec
