#pragma once
// machine.yaml, written beside every results folder's CSVs: the CPU, the build's instruction-set
// level, the GEMM kernels that ran, the compiler and Eigen that made the numbers, so that a
// byte difference between two folders can be explained (docs/development.md, "Reproducing
// results/ byte for byte").
#include <string>

namespace otec {

// The CPU's model name as the kernel reports it ("unknown" where /proc/cpuinfo has none).
std::string cpu_model();

// The record as YAML, one key a line, each with its meaning in a comment.
std::string machine_yaml();

}  // namespace otec
