// The bare products of one minibatch pass through a 256-wide hidden layer (batch 64), as
// Eigen computes them and as core/nn/gemm's kernels do, plus the FMA throughput of one core:
// the peak BM_PpoUpdate's GFLOP/s is set beside. range(0): 0 forward W·A (256×256·256×64),
// 1 weight gradient Δ·Aᵀ (256×64·64×256), 2 input gradient Wᵀ·Δ (256×256ᵀ·256×64);
// range(1): 0 Eigen, 1 the kernels.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>

#include "core/nn/gemm.hpp"

#if defined(EIGEN_VECTORIZE_AVX512)
#include <immintrin.h>
#endif

namespace {

using Eigen::MatrixXf;
using otec::GemmScratch;

void BM_Sgemm(benchmark::State& state) {
  const auto kind = state.range(0);
  const bool kernels = state.range(1) == 1;
  const Eigen::Index width = 256, batch = 64;
  const MatrixXf w = MatrixXf::Random(width, width), a = MatrixXf::Random(width, batch);
  const MatrixXf delta = MatrixXf::Random(width, batch);
  MatrixXf out(width, batch), weight_grad = MatrixXf::Zero(width, width);
  GemmScratch scratch(width, batch);
  for (auto _ : state) {
    switch (kind) {
      case 0:
        if (kernels) {
          otec::product(w, a, out);
        } else {
          out.noalias() = w * a;
        }
        benchmark::DoNotOptimize(out.data());
        break;
      case 1:
        if (kernels) {
          otec::product_add_transposed_rhs(delta, a, weight_grad);
        } else {
          weight_grad.noalias() += delta * a.transpose();
        }
        benchmark::DoNotOptimize(weight_grad.data());
        break;
      default:
        if (kernels) {
          otec::product_transposed_lhs(w, delta, out, scratch);
        } else {
          out.noalias() = w.transpose() * delta;
        }
        benchmark::DoNotOptimize(out.data());
        break;
    }
    benchmark::ClobberMemory();
  }
  const char* const names[] = {"forward W*A", "weight grad D*A^T", "input grad W^T*D"};
  state.SetLabel(std::string(names[kind]) + (kernels ? ", kernels" : ", Eigen"));
  const double flops = 2.0 * width * width * batch;
  state.counters["GFLOP/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * flops / 1e9, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Sgemm)->ArgsProduct({{0, 1, 2}, {0, 1}});

#if defined(EIGEN_VECTORIZE_AVX512)
// Twelve independent chains of 512-bit FMAs: what one core can multiply-add at most.
void BM_FmaPeak(benchmark::State& state) {
  constexpr int kChains = 12;
  constexpr long kSteps = 1 << 16;
  __m512 acc[kChains];
  for (int c = 0; c < kChains; ++c) acc[c] = _mm512_set1_ps(1.0F + static_cast<float>(c) * 1e-7F);
  const __m512 scale = _mm512_set1_ps(0.9999999F), shift = _mm512_set1_ps(1e-7F);
  for (auto _ : state) {
    for (long s = 0; s < kSteps; ++s) {
      for (auto& chain : acc) chain = _mm512_fmadd_ps(chain, scale, shift);
    }
    for (auto& chain : acc) benchmark::DoNotOptimize(chain);
  }
  const double flops = 2.0 * 16 * kChains * kSteps;
  state.counters["GFLOP/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * flops / 1e9, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FmaPeak);
#endif

}  // namespace
