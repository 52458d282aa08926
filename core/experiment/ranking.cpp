#include "core/experiment/ranking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/common/csv.hpp"
#include "core/common/format.hpp"
#include "core/common/text_table.hpp"
#include "core/experiment/continual_metrics.hpp"
#include "core/experiment/method_table.hpp"
#include "core/experiment/metrics.hpp"

namespace otec {
namespace {

constexpr const char* kDash = "—";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One (method, λ) of the results with its runs' metrics, seed by seed.
struct MethodRuns {
  std::string method;
  double lambda = 0.0;
  std::vector<const RunResult*> runs;
  std::vector<ContinualMetrics> metrics;
  std::vector<double> values(double ContinualMetrics::*member) const {
    std::vector<double> out;
    for (const auto& m : metrics) {
      if (!std::isnan(m.*member)) out.push_back(m.*member);
    }
    return out;
  }
  bool learner() const { return method_info(method).kind == MethodKind::learner; }
  std::string label() const {
    return method_info(method).display + (has_strength(method) ? " λ = " + format_double(lambda) : std::string());
  }
};

std::vector<MethodRuns> method_runs(const ResultSet& set) {
  std::vector<MethodRuns> out;
  for (const RunResult& run : set.runs) {
    auto it = std::find_if(out.begin(), out.end(), [&](const MethodRuns& m) {
      return m.method == run.spec.method && m.lambda == run.spec.lambda;
    });
    if (it == out.end()) {
      out.push_back({run.spec.method, run.spec.lambda, {}, {}});
      it = out.end() - 1;
    }
    it->runs.push_back(&run);
    it->metrics.push_back(continual_metrics(run, single_task_reference(set.runs, run.spec.seed), set.reference));
  }
  return out;
}

// Continual World's forward transfer: per task the clipped AUCs averaged over the seeds, then
// (AUC − AUC^b)/(1 − AUC^b), then the mean over the tasks where it is defined.
double forward_transfer_of_means(const MethodRuns& m) {
  if (m.metrics.empty() || m.metrics.front().tasks.empty()) return kNaN;
  double total = 0.0;
  int defined = 0;
  for (std::size_t k = 0; k < m.metrics.front().tasks.size(); ++k) {
    std::vector<double> auc, reference;
    for (const auto& metrics : m.metrics) {
      if (k >= metrics.tasks.size()) continue;
      const TaskTransfer& t = metrics.tasks[k];
      if (std::isnan(t.auc_clipped) || std::isnan(t.auc_reference_clipped)) continue;
      auc.push_back(t.auc_clipped);
      reference.push_back(t.auc_reference_clipped);
    }
    if (auc.empty()) continue;
    const double ft = forward_transfer(summarize(auc).mean, summarize(reference).mean);
    if (std::isnan(ft)) continue;
    total += ft;
    ++defined;
  }
  return defined > 0 ? total / defined : kNaN;
}

// Per run, the energy share after the last task: its net kW summed over the regimes over the
// oracle's sum. A ratio of sums, not a mean of ratios: a regime where the best a plant can do
// is stay shut (oracle 0 kW) counts the loss of running it rather than dividing by zero.
std::vector<double> plant_shares(const MethodRuns& m, const ResultSet& set) {
  std::vector<double> out;
  const auto& oracle = set.reference.oracle_net_kw;
  double optimum = 0.0;
  for (const double kw : oracle) optimum += kw;
  if (oracle.empty() || optimum <= 0.0) return out;
  for (const RunResult* run : m.runs) {
    if (run->plant.empty()) continue;
    double net = 0.0;
    // A physical plant reports its net kW first.
    for (std::size_t k = 0; k < oracle.size(); ++k) net += run->plant.back()[k][0];
    out.push_back(net / optimum);
  }
  return out;
}

std::string interval_cell(const std::vector<double>& values, int decimals, double scale = 1.0) {
  if (values.empty()) return kDash;
  const Interval ci = bootstrap_interval(values);
  return format_fixed(scale * summarize(values).mean, decimals) + " [" + format_fixed(scale * ci.low, decimals) + ", " +
         format_fixed(scale * ci.high, decimals) + "]";
}

std::string p_cell(double p) {
  if (std::isnan(p)) return "n/a";
  return p < 1e-4 ? "< 0.0001" : format_fixed(p, 4);
}

SignificanceRow test(const char* family, const char* metric, const MethodRuns& a, const MethodRuns& b,
                     double ContinualMetrics::*member) {
  const std::vector<double> va = a.values(member), vb = b.values(member);
  SignificanceRow row{family, metric, a.method,  b.method,  a.lambda, b.lambda,
                      0.0,    0.0,    va.size(), vb.size(), kNaN,     kNaN};
  if (!va.empty()) row.mean_a = summarize(va).mean;
  if (!vb.empty()) row.mean_b = summarize(vb).mean;
  if (va.size() >= 2 && vb.size() >= 2) row.p = welch_t_test_p(va, vb);
  return row;
}

void correct(std::vector<SignificanceRow>& rows, std::size_t first) {
  std::map<std::string, std::vector<std::size_t>> families;
  for (std::size_t i = first; i < rows.size(); ++i) families[rows[i].metric].push_back(i);
  for (const auto& [metric, members] : families) {
    std::vector<double> p;
    p.reserve(members.size());
    for (std::size_t i : members) p.push_back(rows[i].p);
    const std::vector<double> adjusted = holm_adjusted(p);
    for (std::size_t j = 0; j < members.size(); ++j) rows[members[j]].p_holm = adjusted[j];
  }
}

// The learners by mean A, best first.
std::vector<const MethodRuns*> learners_by_a(const std::vector<MethodRuns>& groups) {
  std::vector<const MethodRuns*> out;
  for (const auto& g : groups) {
    if (g.learner() && !g.values(&ContinualMetrics::average_performance).empty()) out.push_back(&g);
  }
  std::stable_sort(out.begin(), out.end(), [](const MethodRuns* a, const MethodRuns* b) {
    return summarize(a->values(&ContinualMetrics::average_performance)).mean >
           summarize(b->values(&ContinualMetrics::average_performance)).mean;
  });
  return out;
}

const SignificanceRow* find_row(const std::vector<SignificanceRow>& rows, const std::string& family,
                                const std::string& metric, const MethodRuns& a) {
  for (const auto& r : rows) {
    if (r.family == family && r.metric == metric && r.method_a == a.method && r.lambda_a == a.lambda) return &r;
  }
  return nullptr;
}

std::string holm_cell(const SignificanceRow* row) {
  if (row == nullptr) return kDash;
  return p_cell(row->p) + " / " + p_cell(row->p_holm) + (row->p_holm < kSignificanceLevel ? " *" : "");
}

}  // namespace

std::vector<SignificanceRow> significance_tests(const ResultSet& set) {
  const std::vector<MethodRuns> groups = method_runs(set);
  // Every learner against fine-tuning, the baseline of the method table.
  const auto ppo = std::find_if(groups.begin(), groups.end(),
                                [](const MethodRuns& m) { return has_role(m.method, MethodRole::baseline); });
  const std::vector<const MethodRuns*> ranked = learners_by_a(groups);
  std::vector<SignificanceRow> rows;
  if (ppo == groups.end() || ranked.size() < 2) return rows;
  const std::pair<const char*, double ContinualMetrics::*> metrics[] = {
      {"A", &ContinualMetrics::average_performance},
      {"mean_forgetting_normalized", &ContinualMetrics::mean_forgetting_normalized}};
  for (const auto& [name, member] : metrics) {
    for (const MethodRuns* g : ranked) {
      if (g->method != ppo->method) rows.push_back(test("vs_ppo", name, *g, *ppo, member));
    }
  }
  correct(rows, 0);
  const std::size_t pairs = rows.size();
  const std::size_t top = std::min(kTopMethods, ranked.size());
  for (std::size_t i = 0; i < top; ++i) {
    for (std::size_t j = i + 1; j < top; ++j) {
      rows.push_back(test("top_pairs", "A", *ranked[i], *ranked[j], &ContinualMetrics::average_performance));
    }
  }
  correct(rows, pairs);
  // Each method on SAC against the same method on PPO (sac_ewc against ppo_ewc, sac against ppo):
  // which base learner the method does better on, Holm-corrected over these pairs alone.
  const std::size_t learners = rows.size();
  for (const auto& [name, member] : metrics) {
    for (const MethodRuns* g : ranked) {
      if (method_info(g->method).learner != LearnerKind::sac) continue;
      const std::string counterpart = "ppo" + g->method.substr(3);
      const auto on_ppo =
          std::find_if(groups.begin(), groups.end(), [&](const MethodRuns& m) { return m.method == counterpart; });
      if (on_ppo != groups.end()) rows.push_back(test("sac_vs_ppo", name, *g, *on_ppo, member));
    }
  }
  correct(rows, learners);
  return rows;
}

std::string significance_csv(const std::vector<SignificanceRow>& rows) {
  CsvTable table({"family", "metric", "method_a", "lambda_a", "method_b", "lambda_b", "mean_a", "mean_b", "n_a", "n_b",
                  "p", "p_holm"});
  for (const auto& r : rows) {
    table.add(CsvRow()
                  .add(r.family)
                  .add(r.metric)
                  .add(r.method_a)
                  .add(r.lambda_a)
                  .add(r.method_b)
                  .add(r.lambda_b)
                  .add(r.mean_a)
                  .add(r.mean_b)
                  .add(r.n_a)
                  .add(r.n_b)
                  .add_or_blank(r.p)
                  .add_or_blank(r.p_holm));
  }
  return table.text();
}

std::string ranking_table(const ResultSet& set) {
  const std::vector<MethodRuns> groups = method_runs(set);
  const std::vector<SignificanceRow> rows = significance_tests(set);
  const std::string head = "### Ranking — which differences are significant (docs/benchmark.md)\n\n";
  if (rows.empty()) return head + "Needs PPO and at least one more learner.\n";
  std::vector<const MethodRuns*> order = learners_by_a(groups);
  for (const auto& g : groups) {
    if (!g.learner()) order.push_back(&g);
  }
  const bool plant = !set.reference.oracle_net_kw.empty();
  std::vector<std::string> header = {
      "rank", "method", "n", "A", "mean F (normalized)", "FT (mean of seeds)", "FT (of seed means, CW)"};
  if (plant) header.emplace_back("share of the optimum net kW after the last task");
  header.insert(header.end(), {"A vs PPO: p / Holm", "F vs PPO: p / Holm"});
  TextTable t(header);
  int rank = 0;
  for (const MethodRuns* g : order) {
    std::vector<std::string> row = {g->learner() ? std::to_string(++rank) : kDash,
                                    g->label(),
                                    std::to_string(g->runs.size()),
                                    interval_cell(g->values(&ContinualMetrics::average_performance), 3),
                                    interval_cell(g->values(&ContinualMetrics::mean_forgetting_normalized), 3),
                                    interval_cell(g->values(&ContinualMetrics::mean_forward_transfer), 3)};
    const double cw = forward_transfer_of_means(*g);
    row.push_back(std::isnan(cw) ? kDash : format_fixed(cw, 3));
    if (plant) {
      // single_task has no agent trained through every task: its last agent knows the last task only.
      const std::vector<double> shares =
          method_info(g->method).one_agent ? plant_shares(*g, set) : std::vector<double>{};
      row.push_back(shares.empty() ? kDash : interval_cell(shares, 1, 100.0) + " %");
    }
    row.push_back(holm_cell(find_row(rows, "vs_ppo", "A", *g)));
    row.push_back(holm_cell(find_row(rows, "vs_ppo", "mean_forgetting_normalized", *g)));
    t.add_row(row);
  }
  TextTable pairs({"method", "beside", "A", "A beside", "p", "p (Holm)"});
  std::vector<std::string> significant;
  for (const auto& r : rows) {
    const bool holds = r.p_holm < kSignificanceLevel;
    const std::string a = method_info(r.method_a).display, b = method_info(r.method_b).display;
    if (r.family == "top_pairs") {
      pairs.add_row({a, b, format_fixed(r.mean_a, 3), format_fixed(r.mean_b, 3), p_cell(r.p),
                     p_cell(r.p_holm) + (holds ? " *" : "")});
    }
    if (!holds) continue;
    const bool higher = r.mean_a > r.mean_b;
    std::string finding = a;
    if (r.metric == "A") {
      finding += (higher ? " above " : " below ") + b + " on A";
    } else {
      finding += (higher ? " forgets more than " : " forgets less than ") + b;
    }
    finding += " (Holm p " + p_cell(r.p_holm) + ")";
    significant.push_back(finding);
  }
  return head +
         "Learners ranked by A, then the references and controllers. Mean over seeds [90 % percentile-bootstrap "
         "interval]. p: Welch's two-sided t-test against PPO over the seeds; Holm: the same corrected by Holm's "
         "step-down method over all learners' tests of that metric (* below " +
         format_fixed(kSignificanceLevel, 2) +
         "). FT (mean of seeds) averages each seed's FT_k = (AUC_k − AUC_k^b)/(1 − AUC_k^b); FT (of seed means, "
         "CW) takes Continual World's order: the AUCs averaged over the seeds first, then the ratio (the two differ "
         "when 1 − AUC^b varies across seeds); both on scores clipped to [0, 1], where a success rate lies. Mean F "
         "is over the tasks but the last; Continual World averages over all N, the last one's 0 (OTEC-World's "
         "report gives both)." +
         (plant ? std::string(
                      " The share of the optimum is the net kW summed over the regimes after the last task over the "
                      "oracle's sum.")
                : std::string()) +
         "\n\n" + t.markdown() + "\nThe top " + std::to_string(std::min(kTopMethods, order.size())) +
         " learners by A, pair by pair (Holm over the pairs):\n\n" + pairs.markdown() +
         "\nSignificant after Holm: " + (significant.empty() ? std::string("none") : join(significant, "; ")) + ".\n";
}

}  // namespace otec
