#pragma once
// The kernel set a GemmPath names (automatic: the one chosen for this CPU), for core/nn's
// callers of the raw kernels (gemm.cpp, adam.cpp). InputError for a set the CPU cannot run.
#include "core/nn/gemm.hpp"
#include "core/nn/gemm_kernels.hpp"

namespace otec {

const gemm::Kernels& simd_kernels(GemmPath path = GemmPath::automatic);

}  // namespace otec
