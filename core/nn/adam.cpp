#include "core/nn/adam.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#if defined(EIGEN_VECTORIZE_AVX512)
#include <immintrin.h>
#define OTEC_ADAM_KERNEL 1
#else
#define OTEC_ADAM_KERNEL 0
#endif

namespace otec {

namespace {

// Floats per block: the block's gradient, moments and parameters (16 KiB each) stay in L1
// between the moment updates and the parameter update. A multiple of the packet size, so
// every block but the last is whole packets, as the unblocked expressions were.
constexpr Eigen::Index kBlock = 4096;

// The floats one step uses, computed once per step from the double-precision settings.
struct StepCoefficients {
  float b1, b2;      // the moments' decay rates
  float step_size;   // learning rate / (1 − β1^t)
  float root_bias2;  // √(1 − β2^t)
  float eps;
};

StepCoefficients coefficients(const AdamConfig& config, std::int64_t t) {
  const double bias1 = 1.0 - std::pow(config.beta1, static_cast<double>(t));
  const double bias2 = 1.0 - std::pow(config.beta2, static_cast<double>(t));
  return {static_cast<float>(config.beta1), static_cast<float>(config.beta2),
          static_cast<float>(config.learning_rate / bias1), static_cast<float>(std::sqrt(bias2)),
          static_cast<float>(config.eps)};
}

}  // namespace

// x·factor + addend in one rounding. A moment's update β·m + (1 − β)·g is this with
// x = g, addend = β·m: the form GCC's contraction gave the native build's expressions, written
// out so that the floats no longer depend on the optimizer (-O1, -ffp-contract=off).
struct FusedMultiplyAdd {
  float factor;
  float operator()(float x, float addend) const { return std::fma(x, factor, addend); }
  template <typename Packet>
  Packet packetOp(const Packet& x, const Packet& addend) const {
    return Eigen::internal::pmadd(x, Eigen::internal::pset1<Packet>(factor), addend);
  }
};

}  // namespace otec

template <>
struct Eigen::internal::functor_traits<otec::FusedMultiplyAdd> {
  enum { Cost = 2 * NumTraits<float>::MulCost, PacketAccess = true };
};

namespace otec {

namespace {

// The step as Eigen expressions over [start, start + g.size()): the definition the kernel
// below reproduces, and what runs where it does not (the last floats short of a packet,
// storage not aligned to packets, builds without AVX-512).
void update_by_eigen(const StepCoefficients& c, Eigen::Index start, const Eigen::Ref<const Eigen::VectorXf>& g,
                     Eigen::VectorXf& m_all, Eigen::VectorXf& v_all, Eigen::Ref<Eigen::VectorXf>& params) {
  auto m = m_all.segment(start, g.size());
  auto v = v_all.segment(start, g.size());
  m = g.binaryExpr(c.b1 * m, FusedMultiplyAdd{1.0F - c.b1});
  v = g.cwiseAbs2().binaryExpr(c.b2 * v, FusedMultiplyAdd{1.0F - c.b2});
  params.segment(start, g.size()).array() -= c.step_size * m.array() / (v.array().sqrt() / c.root_bias2 + c.eps);
}

// Whether Eigen's loops over a vector starting at p run whole packets from its first float
// (no scalar head). Eigen allocates the moments so; the parameters are checked.
bool packet_aligned(const float* p) {
  return reinterpret_cast<std::uintptr_t>(p) % sizeof(Eigen::internal::packet_traits<float>::type) == 0;
}

#if OTEC_ADAM_KERNEL
// The whole packets of the step in one pass, each packet through the operations Eigen's
// vectorized loops apply to it — the fused moments, then Eigen's √, its fast psqrt (one
// Newton step on rsqrt14) — so the floats are the expressions' own. One pass instead of
// three loads and stores each vector once per packet; the time is then the L3 traffic of
// the four vectors (a variant without the divisions was no faster). For packet-aligned
// moments and parameters; returns how many floats it updated (all whole packets).
Eigen::Index update_packets(const StepCoefficients& c, const float* g, float grad_scale, float* m, float* v,
                            float* params, Eigen::Index size) {
  const __m512 b1 = _mm512_set1_ps(c.b1), keep1 = _mm512_set1_ps(1.0F - c.b1);
  const __m512 b2 = _mm512_set1_ps(c.b2), keep2 = _mm512_set1_ps(1.0F - c.b2);
  const __m512 step_size = _mm512_set1_ps(c.step_size), root_bias2 = _mm512_set1_ps(c.root_bias2);
  const __m512 eps = _mm512_set1_ps(c.eps), scale = _mm512_set1_ps(grad_scale);
  const bool scaled = grad_scale != 1.0F;
  const Eigen::Index packets = size / 16 * 16;
  for (Eigen::Index i = 0; i < packets; i += 16) {
    __m512 gi = _mm512_loadu_ps(g + i);
    if (scaled) gi = _mm512_mul_ps(gi, scale);  // rounded to float first, as clipping in place did
    const __m512 mi = _mm512_fmadd_ps(gi, keep1, _mm512_mul_ps(b1, _mm512_load_ps(m + i)));
    const __m512 vi = _mm512_fmadd_ps(_mm512_mul_ps(gi, gi), keep2, _mm512_mul_ps(b2, _mm512_load_ps(v + i)));
    _mm512_store_ps(m + i, mi);
    _mm512_store_ps(v + i, vi);
    const __m512 denominator =
        _mm512_add_ps(_mm512_div_ps(Eigen::internal::psqrt<Eigen::internal::Packet16f>(vi), root_bias2), eps);
    const __m512 change = _mm512_div_ps(_mm512_mul_ps(step_size, mi), denominator);
    _mm512_store_ps(params + i, _mm512_sub_ps(_mm512_load_ps(params + i), change));
  }
  return packets;
}
#endif

}  // namespace

Adam::Adam(AdamConfig config, Eigen::Index size)
    : config_(config),
      m_(Eigen::VectorXf::Zero(size)),
      v_(Eigen::VectorXf::Zero(size)),
      scaled_(Eigen::VectorXf::Zero(std::min(size, kBlock))) {}

void Adam::step(Eigen::Ref<Eigen::VectorXf> params, const Eigen::Ref<const Eigen::VectorXf>& grads, float grad_scale) {
  ++t_;
  const StepCoefficients c = coefficients(config_, t_);
  if (!packet_aligned(params.data())) {
    // Eigen's loop over the parameters then starts with scalars, and blocks would add some at
    // every block's start: run the definition over the whole vector (no caller in this
    // project takes this path; PpoAgent's parameters are Eigen-allocated).
    if (grad_scale == 1.0F) {
      update_by_eigen(c, 0, grads, m_, v_, params);
    } else {
      const Eigen::VectorXf scaled = grads * grad_scale;
      update_by_eigen(c, 0, scaled, m_, v_, params);
    }
    return;
  }
  Eigen::Index done = 0;
#if OTEC_ADAM_KERNEL
  done = update_packets(c, grads.data(), grad_scale, m_.data(), v_.data(), params.data(), grads.size());
#endif
  // The rest, in blocks; after the kernel, fewer floats than a packet, starting aligned, so
  // Eigen's loops take them one by one exactly as they took a block's last floats before.
  // Blocks starting at multiples of a packet leave the scalar floats where the whole-vector
  // expressions have them only when the parameters are aligned as the moments are.
  for (Eigen::Index start = done; start < grads.size(); start += kBlock) {
    const Eigen::Index size = std::min(kBlock, grads.size() - start);
    if (grad_scale == 1.0F) {
      update_by_eigen(c, start, grads.segment(start, size), m_, v_, params);
    } else {
      // Rounded to float first, exactly as clipping the whole gradient in place would.
      scaled_.head(size) = grads.segment(start, size) * grad_scale;
      update_by_eigen(c, start, scaled_.head(size), m_, v_, params);
    }
  }
}

float clip_scale(float norm, float max_norm) {
  const float coef = max_norm / (norm + 1e-6f);
  return coef < 1.0f ? coef : 1.0f;
}

float clip_grad_norm(Eigen::Ref<Eigen::VectorXf> grads, float max_norm) {
  const float norm = grads.norm();
  const float scale = clip_scale(norm, max_norm);
  if (scale < 1.0f) grads *= scale;
  return norm;
}

}  // namespace otec
