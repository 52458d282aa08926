#pragma once
// The interface between core/nn (gemm, which chooses the operands' layout, and Adam) and their
// SIMD kernels, one set per instruction set, chosen at run time. Plain pointers and strides only:
// the AVX-512 set is compiled with AVX-512 enabled, so it must share no inline function
// (Eigen, the standard library's algorithms) with the rest of the program, whose copy the
// linker could otherwise take from it and run on a CPU without AVX-512.
//
// Every set computes every element in one order, the canonical one:
//   sum = 0; for l = 0 .. depth − 1: sum = fma(A(i,l), B(l,j), sum)   (one rounding each)
//   value = accumulate ? C(i,j) + sum : sum; value += bias; value = max(0, value); gate.
// Lanes only run over i (different elements), never over l, so the vector width, the tile
// shape and the order in which tiles are visited change no bit: AVX2 and AVX-512 give the
// same floats, and so does the scalar loop the tests hold them to.
#include <cstddef>

namespace otec::gemm {

using Index = std::ptrdiff_t;

// C(i,j) for i < rows, j < cols: A(i,l) = a[i·a_row + l·a_depth] (a_row 1 for the vector
// sets: the lanes run along i; any for the scalar one), B(l,j) = b[l·b_depth + j·b_col] (broadcast), C(i,j) = c[i·c_row
// + j·c_col] (written as vectors when c_row is 1, element by element otherwise).
struct Multiply {
  Index rows = 0, cols = 0, depth = 0;
  const float* a = nullptr;
  Index a_row = 1, a_depth = 0;
  const float* b = nullptr;
  Index b_depth = 0, b_col = 0;
  float* c = nullptr;
  Index c_row = 1, c_col = 0;
  bool accumulate = false;          // C + sum instead of sum
  const float* row_bias = nullptr;  // then + row_bias[i]
  const float* col_bias = nullptr;  // then + col_bias[j]
  bool relu = false;                // then max(0, ·), as _mm_max_ps(0, x): NaN stays NaN
  const float* gate = nullptr;      // then 0 where gate[i·gate_row + j·gate_col] is not > 0
  Index gate_row = 0, gate_col = 0;
};

// d(j,i) = s(i,j) for s rows × cols (column stride lds), d column stride ldd; with a gate
// (laid out as d), +0 where the gate is not > 0. Moves floats only: no rounding.
struct Transpose {
  const float* s = nullptr;
  Index rows = 0, cols = 0, lds = 0;
  float* d = nullptr;
  Index ldd = 0;
  const float* gate = nullptr;
};

// One Adam step over `size` floats, each through the operations of Adam's definition in
// order (core/nn/adam.cpp): g = g·scale when scaled; m = fma(g, keep1, b1·m);
// v = fma(g·g, keep2, b2·v); θ = θ − (step_size·m) / (√v / root_bias2 + eps), √ exact.
// Element-wise only, so every width gives the same floats.
struct AdamStep {
  const float* g = nullptr;
  float scale = 1.0F;
  bool scaled = false;
  float *m = nullptr, *v = nullptr, *params = nullptr;
  Index size = 0;
  float b1 = 0, keep1 = 0, b2 = 0, keep2 = 0, step_size = 0, root_bias2 = 0, eps = 0;
};

struct Kernels {
  const char* name;  // "scalar", "avx2" or "avx512"
  void (*multiply)(const Multiply&);
  void (*transpose)(const Transpose&);
  void (*adam)(const AdamStep&);
};

// One element at a time: any CPU.
Kernels scalar_kernels();
// AVX2 + FMA (x86-64-v3); the others only where the CPU has them (core/nn/gemm checks).
Kernels avx2_kernels();
// AVX-512F.
Kernels avx512_kernels();

}  // namespace otec::gemm
