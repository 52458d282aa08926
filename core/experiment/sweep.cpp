#include "core/experiment/sweep.hpp"

#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "core/experiment/method_table.hpp"

namespace otec {

std::vector<RunSpec> run_matrix(const Config& config) {
  const ExperimentConfig& e = config.experiment;
  std::vector<RunSpec> specs;
  for (const auto& method : e.methods) {
    std::vector<double> lambdas = e.lambda.empty() ? std::vector<double>{method_strength(config, method)} : e.lambda;
    if (!has_strength(method)) lambdas = {0.0};
    for (double lambda : lambdas) {
      for (int seed : e.seeds) specs.push_back({method, lambda, seed});
    }
  }
  return specs;
}

std::vector<RunResult> run_sweep(const Config& config, const ExperimentData& data, const std::vector<RunSpec>& specs,
                                 const std::vector<std::size_t>& tasks, int threads, const RunObserver& observer,
                                 const std::vector<std::optional<ResumePoint>>* resume) {
  std::vector<RunResult> results(specs.size());
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&] {
    for (std::size_t i = next++; i < specs.size(); i = next++) {
      try {
        if (observer.stop_requested()) {
          results[i] = resume != nullptr && (*resume)[i] ? (*resume)[i]->history : RunResult{};
          results[i].spec = specs[i];
          results[i].tasks = tasks;
          if (results[i].rewards.size() != tasks.size()) results[i].status = RunStatus::interrupted;
          continue;
        }
        const MethodInfo& method = method_info(specs[i].method);
        if (method.controller != nullptr) {
          results[i] = method.controller(config, data, specs[i], tasks);
          continue;
        }
        const auto hooks = make_method_hooks(specs[i], config);
        const ResumePoint* from = resume != nullptr && (*resume)[i] ? &*(*resume)[i] : nullptr;
        results[i] = run_protocol(config, data, specs[i], tasks, hooks.get(), observer, from);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = specs.size();  // stop handing out runs
      }
    }
  };
  const auto count = static_cast<std::size_t>(std::max(1, std::min<int>(threads, static_cast<int>(specs.size()))));
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < count; ++t) pool.emplace_back(worker);
  worker();
  for (auto& thread : pool) thread.join();
  if (failure) std::rethrow_exception(failure);
  return results;
}

}  // namespace otec
