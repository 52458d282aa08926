#pragma once
// Continual-learning metrics of one run's evaluation matrix R[j][k] (paper §3.9, §4.5–4.6)
// and mean ± std over seeds.
#include <cstdint>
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

// A percentile-bootstrap interval of the mean over seeds (docs/methods.md): `resamples` resamples
// of the values with replacement, drawn from a fixed seed so the same values always give the
// same interval, and the (1 − level)/2 and (1 + level)/2 quantiles of their means (linear
// interpolation between order statistics, numpy's default). NaN bounds for no values.
struct Interval {
  double low = 0.0;
  double high = 0.0;
};
inline constexpr double kBootstrapLevel = 0.90;
inline constexpr int kBootstrapResamples = 4000;
inline constexpr std::uint64_t kBootstrapSeed = 20170101;
Interval bootstrap_interval(const std::vector<double>& values, double level = kBootstrapLevel,
                            int resamples = kBootstrapResamples, std::uint64_t seed = kBootstrapSeed);

// q-quantile (0 ≤ q ≤ 1) of sorted values by linear interpolation between order statistics.
double sorted_quantile(const std::vector<double>& sorted, double q);

// Two-sided p-value of Student's t distribution with `dof` (real) degrees of freedom.
double student_t_two_sided_p(double t, double dof);

// Welch's two-sample t-test p-value (two-sided); NaN when undefined (n < 2 or zero variance).
double welch_t_test_p(const std::vector<double>& a, const std::vector<double>& b);

// Holm's step-down correction of a family of p-values (Holm 1979): the i-th smallest of m is
// multiplied by m − i + 1, made non-decreasing in that order and capped at 1, so rejecting each
// adjusted p < α holds the family-wise error at α. NaN entries are not tests: they stay NaN
// and do not count in m.
std::vector<double> holm_adjusted(const std::vector<double>& p);

}  // namespace otec
