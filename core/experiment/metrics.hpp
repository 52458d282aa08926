#pragma once
// Continual-learning metrics of one run's evaluation matrix R[j][k] (paper §3.9, §4.5–4.6)
// and mean ± std over seeds.
#include <vector>

namespace otec {

struct RunMetrics {
  std::vector<double> forgetting;  // F_k = R[k][k] − R[last][k] for each task but the last (Eq. 16)
  double stability = 0.0;          // S = R[last][first task] (Eq. 13/17)
  double plasticity = 0.0;         // P = R[last][last task]
  double j_sp = 0.0;               // α·S + (1 − α)·P (Eq. 14)
  double avg_final = 0.0;          // mean over all evaluated regimes of R[last][k]
  double mean_forgetting = 0.0;    // mean of forgetting (0 with a single task)
};

// rewards[j][k]: after training task j (regime tasks[j]), on regime k.
RunMetrics compute_metrics(const std::vector<std::vector<double>>& rewards, const std::vector<std::size_t>& tasks,
                           double sp_alpha);

struct Summary {
  double mean = 0.0;
  double std = 0.0;  // sample standard deviation (n − 1); 0 when n = 1
  std::size_t n = 0;
};
Summary summarize(const std::vector<double>& values);

// Two-sided p-value of Student's t distribution with `dof` (real) degrees of freedom.
double student_t_two_sided_p(double t, double dof);

// Welch's two-sample t-test p-value (two-sided); NaN when undefined (n < 2 or zero variance).
double welch_t_test_p(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace otec
