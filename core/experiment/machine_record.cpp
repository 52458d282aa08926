#include "core/experiment/machine_record.hpp"

#include <Eigen/Core>
#include <fstream>
#include <sstream>

#include "core/nn/gemm.hpp"

#ifndef OTEC_BUILD_LEVEL
#define OTEC_BUILD_LEVEL "unknown"
#endif
#ifndef OTEC_BUILD_FLAGS
#define OTEC_BUILD_FLAGS ""
#endif
#ifndef OTEC_REFERENCE_BUILD
#define OTEC_REFERENCE_BUILD 0
#endif

namespace otec {

namespace {

// A YAML double-quoted scalar.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string cpu_features() {
  std::string features;
#if defined(__x86_64__)
  const auto add = [&features](bool has, const char* name) {
    if (has) features += (features.empty() ? "" : " ") + std::string(name);
  };
  add(__builtin_cpu_supports("avx2"), "avx2");
  add(__builtin_cpu_supports("fma"), "fma");
  add(__builtin_cpu_supports("avx512f"), "avx512f");
#endif
  return features;
}

#if defined(__clang__)
constexpr const char* kCompiler = "clang ";
#else
constexpr const char* kCompiler = "GCC ";
#endif

}  // namespace

std::string cpu_model() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) != 0) continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) break;
    const auto begin = line.find_first_not_of(" \t", colon + 1);
    return begin == std::string::npos ? "unknown" : line.substr(begin);
  }
  return "unknown";
}

std::string machine_yaml() {
  std::ostringstream out;
  out << "# The machine and build that wrote this folder. The reference build gives the same bytes on\n"
         "# every x86-64-v3 CPU whichever GEMM kernels it picks; other builds round differently.\n";
  out << "cpu: " << quoted(cpu_model()) << "  # /proc/cpuinfo's model name\n";
  out << "cpu_features: " << quoted(cpu_features()) << "  # of those the kernels choose by\n";
  out << "build_level: " << OTEC_BUILD_LEVEL << "  # -march of the build\n";
  out << "reference_build: " << (OTEC_REFERENCE_BUILD ? "true" : "false")
      << "  # the portable x86-64-v3 Release build by GCC 12 that made results/\n";
  out << "gemm_kernels: " << gemm_path_name(automatic_gemm_path()) << "  # the kernel set that ran\n";
  out << "compiler: " << quoted(std::string(kCompiler) + __VERSION__) << "\n";
  out << "flags: " << quoted(OTEC_BUILD_FLAGS) << "\n";
  out << "eigen: " << EIGEN_WORLD_VERSION << "." << EIGEN_MAJOR_VERSION << "." << EIGEN_MINOR_VERSION << "\n";
  out << "otec_crl: " << OTEC_VERSION << "\n";
  return out.str();
}

}  // namespace otec
