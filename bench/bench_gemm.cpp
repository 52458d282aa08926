// The bare products of one minibatch pass through a 256-wide hidden layer (batch 64), as
// Eigen computes them and as each of core/nn/gemm's kernel sets does, plus the FMA throughput
// of one core at 256 and 512 bits: the peaks BM_PpoUpdate's GFLOP/s is set beside.
// BM_Sgemm range(0): 0 forward W·A (256×256·256×64), 1 weight gradient Δ·Aᵀ (256×64·64×256),
// 2 input gradient Wᵀ·Δ (256×256ᵀ·256×64); range(1): 0 Eigen, 1 scalar, 2 AVX2, 3 AVX-512.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <string>

#include "core/nn/gemm.hpp"

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace {

using Eigen::MatrixXf;
using otec::GemmPath;
using otec::GemmScratch;

void BM_Sgemm(benchmark::State& state) {
  const auto kind = state.range(0);
  const GemmPath paths[] = {GemmPath::automatic, GemmPath::scalar, GemmPath::avx2, GemmPath::avx512};
  const bool eigen = state.range(1) == 0;
  const GemmPath path = paths[state.range(1)];
  if (!eigen && !otec::gemm_path_supported(path)) {
    state.SkipWithError("this CPU cannot run these kernels");
    return;
  }
  const Eigen::Index width = 256, batch = 64;
  const MatrixXf w = MatrixXf::Random(width, width), a = MatrixXf::Random(width, batch);
  const MatrixXf delta = MatrixXf::Random(width, batch);
  MatrixXf out(width, batch), weight_grad = MatrixXf::Zero(width, width);
  GemmScratch scratch(width, batch);
  for (auto _ : state) {
    switch (kind) {
      case 0:
        if (eigen) {
          out.noalias() = w * a;
        } else {
          otec::product(w, a, out, {}, &scratch, path);
        }
        benchmark::DoNotOptimize(out.data());
        break;
      case 1:
        if (eigen) {
          weight_grad.noalias() = delta * a.transpose();
        } else {
          otec::product_transposed_rhs(delta, a, weight_grad, path);  // written, as the trainer does
        }
        benchmark::DoNotOptimize(weight_grad.data());
        break;
      default:
        if (eigen) {
          out.noalias() = w.transpose() * delta;
        } else {
          otec::product_transposed_lhs(w, delta, out, scratch, {}, path);
        }
        benchmark::DoNotOptimize(out.data());
        break;
    }
    benchmark::ClobberMemory();
  }
  const char* const names[] = {"forward W*A", "weight grad D*A^T", "input grad W^T*D"};
  state.SetLabel(std::string(names[kind]) + ", " + (eigen ? "Eigen" : otec::gemm_path_name(path)));
  const double flops = 2.0 * width * width * batch;
  state.counters["GFLOP/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * flops / 1e9, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Sgemm)->ArgsProduct({{0, 1, 2}, {0, 1, 2, 3}});

#if defined(__x86_64__)
constexpr int kChains = 12;  // independent chains: more than the FMA units' latency × count
constexpr long kSteps = 1 << 16;

__attribute__((target("avx2,fma"))) void fma_chains_256(float* out) {
  __m256 acc[kChains];
  for (int c = 0; c < kChains; ++c) acc[c] = _mm256_set1_ps(1.0F + static_cast<float>(c) * 1e-7F);
  const __m256 scale = _mm256_set1_ps(0.9999999F), shift = _mm256_set1_ps(1e-7F);
  for (long s = 0; s < kSteps; ++s) {
    for (auto& chain : acc) chain = _mm256_fmadd_ps(chain, scale, shift);
  }
  for (int c = 0; c < kChains; ++c) _mm256_storeu_ps(out + 8 * c, acc[c]);
}

__attribute__((target("avx512f"))) void fma_chains_512(float* out) {
  __m512 acc[kChains];
  for (int c = 0; c < kChains; ++c) acc[c] = _mm512_set1_ps(1.0F + static_cast<float>(c) * 1e-7F);
  const __m512 scale = _mm512_set1_ps(0.9999999F), shift = _mm512_set1_ps(1e-7F);
  for (long s = 0; s < kSteps; ++s) {
    for (auto& chain : acc) chain = _mm512_fmadd_ps(chain, scale, shift);
  }
  for (int c = 0; c < kChains; ++c) _mm512_storeu_ps(out + 16 * c, acc[c]);
}

// What one core can multiply-add at most: range(0) is the width in bits, 256 or 512.
void BM_FmaPeak(benchmark::State& state) {
  const bool wide = state.range(0) == 512;
  if (!otec::gemm_path_supported(wide ? GemmPath::avx512 : GemmPath::avx2)) {
    state.SkipWithError("this CPU has no FMA of this width");
    return;
  }
  alignas(64) float out[16 * kChains];
  for (auto _ : state) {
    if (wide) {
      fma_chains_512(out);
    } else {
      fma_chains_256(out);
    }
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
  }
  const double flops = 2.0 * (wide ? 16 : 8) * kChains * kSteps;
  state.counters["GFLOP/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * flops / 1e9, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FmaPeak)->Arg(256)->Arg(512);
#endif

}  // namespace
