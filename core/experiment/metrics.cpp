#include "core/experiment/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/common/rng.hpp"

namespace otec {

RunMetrics compute_metrics(const std::vector<std::vector<double>>& rewards, const std::vector<std::size_t>& tasks,
                           double sp_alpha) {
  RunMetrics m;
  if (rewards.empty()) return m;
  const auto& last = rewards.back();
  for (std::size_t j = 0; j + 1 < tasks.size(); ++j) m.forgetting.push_back(rewards[j][tasks[j]] - last[tasks[j]]);
  m.stability = last[tasks.front()];
  m.plasticity = last[tasks.back()];
  m.j_sp = sp_alpha * m.stability + (1.0 - sp_alpha) * m.plasticity;
  double sum = 0.0;
  for (double r : last) sum += r;
  m.avg_final = sum / static_cast<double>(last.size());
  double forgotten = 0.0;
  for (double f : m.forgetting) forgotten += f;
  m.mean_forgetting = m.forgetting.empty() ? 0.0 : forgotten / static_cast<double>(m.forgetting.size());
  return m;
}

Summary summarize(const std::vector<double>& values) {
  Summary s;
  s.n = values.size();
  if (s.n == 0) return s;
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(s.n);
  if (s.n > 1) {
    double squares = 0.0;
    for (double v : values) squares += (v - s.mean) * (v - s.mean);
    s.std = std::sqrt(squares / static_cast<double>(s.n - 1));
  }
  return s;
}

double sorted_quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double h = q * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(h));
  if (below + 1 >= sorted.size()) return sorted.back();
  return sorted[below] + (h - static_cast<double>(below)) * (sorted[below + 1] - sorted[below]);
}

Interval bootstrap_interval(const std::vector<double>& values, double level, int resamples, std::uint64_t seed) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (values.empty() || resamples < 1) return {nan, nan};
  Rng rng(seed);
  const std::size_t n = values.size();
  std::vector<double> means(static_cast<std::size_t>(resamples));
  for (double& mean : means) {
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) sum += values[rng.below(n)];
    mean = sum / static_cast<double>(n);
  }
  std::sort(means.begin(), means.end());
  return {sorted_quantile(means, (1.0 - level) / 2.0), sorted_quantile(means, (1.0 + level) / 2.0)};
}

namespace {

// Continued fraction of the incomplete beta function (Numerical Recipes, betacf), by the
// modified Lentz method.
double beta_continued_fraction(double a, double b, double x) {
  constexpr double tiny = 1e-300;
  const double qab = a + b, qap = a + 1.0, qam = a - 1.0;
  double c = 1.0, d = 1.0 - qab * x / qap;
  if (std::abs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 500; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < 1e-15) break;
  }
  return h;
}

// Regularized incomplete beta I_x(a, b).
double incomplete_beta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double front =
      std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_continued_fraction(a, b, x) / a;
  return 1.0 - front * beta_continued_fraction(b, a, 1.0 - x) / b;
}

}  // namespace

double welch_t_test_p(const std::vector<double>& a, const std::vector<double>& b) {
  const Summary sa = summarize(a), sb = summarize(b);
  if (sa.n < 2 || sb.n < 2) return std::numeric_limits<double>::quiet_NaN();
  const double va = sa.std * sa.std / static_cast<double>(sa.n), vb = sb.std * sb.std / static_cast<double>(sb.n);
  if (va + vb == 0.0) return std::numeric_limits<double>::quiet_NaN();
  const double t = (sa.mean - sb.mean) / std::sqrt(va + vb);
  const double dof =
      (va + vb) * (va + vb) / (va * va / static_cast<double>(sa.n - 1) + vb * vb / static_cast<double>(sb.n - 1));
  return student_t_two_sided_p(t, dof);
}

double student_t_two_sided_p(double t, double dof) {
  // p = I_{ν/(ν+t²)}(ν/2, ½).
  return incomplete_beta(dof / 2.0, 0.5, dof / (dof + t * t));
}

std::vector<double> holm_adjusted(const std::vector<double>& p) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!std::isnan(p[i])) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(), [&p](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> adjusted(p.size(), std::numeric_limits<double>::quiet_NaN());
  const double m = static_cast<double>(order.size());
  double running = 0.0;
  for (std::size_t rank = 0; rank < order.size(); ++rank) {
    running = std::max(running, std::min(1.0, (m - static_cast<double>(rank)) * p[order[rank]]));
    adjusted[order[rank]] = running;
  }
  return adjusted;
}

}  // namespace otec
