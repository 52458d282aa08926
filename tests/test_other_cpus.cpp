// The reference build on another CPU: QEMU's user-mode emulation of a Haswell (AVX2 and FMA,
// no AVX-512), where the GEMM and Adam kernels pick their AVX2 set, must train to the bytes of
// this machine's run. The emulator computes every floating-point instruction exactly as IEEE
// specifies, so a kernel whose floats depended on the vector width, or a CPU-specific
// approximation (an rsqrt estimate), would show here as it would on a real machine of that kind.
#include <catch2/catch.hpp>
#include <filesystem>

#include "tests/cli_runner.hpp"
#include "tests/committed_results.hpp"
#include "tests/synthetic_netcdf.hpp"

using otec::test::run_cli;
using otec::test::run_shell;
using otec::test::slurp;

TEST_CASE("under an emulated Haswell (no AVX-512) training gives this machine's bytes", "[cpu][cli]") {
  if (!otec::test::reference_build()) {
    WARN("skipped: only the portable reference build runs on an emulated Haswell");
    return;
  }
  if (run_shell("command -v qemu-x86_64 >/dev/null").status != 0) {
    WARN("skipped: qemu-x86_64 is not installed (scripts/setup.sh installs qemu-user)");
    return;
  }
  otec::test::TempDir dir;
  const std::string smoke = std::string(OTEC_SOURCE_DIR) + "/configs/smoke.yaml";
  // SAC with its schedule shrunk to the smoke config's 64 steps a task, so that it takes gradient steps.
  const std::string args = " -q train " + smoke +
                           " --methods ppo,ppo_ewc,sac --seeds 1 --threads 1 --set sac.update_after=16 --set "
                           "sac.update_every=16 --set sac.start_steps=32 --set sac.batch_size=16 --out ";
  REQUIRE(run_cli(args + dir.file("here")).status == 0);
  const auto emulated = run_shell("qemu-x86_64 -cpu Haswell " + std::string(OTEC_CRL_BIN) + args + dir.file("haswell"));
  INFO(emulated.err);
  REQUIRE(emulated.status == 0);
  const std::string machine = slurp(dir.path() / "haswell/machine.yaml");
  CHECK(machine.find("gemm_kernels: avx2") != std::string::npos);
  CHECK(machine.find("avx512f") == std::string::npos);
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path() / "here")) {
    if (entry.path().extension() != ".csv") continue;
    ++files;
    INFO(entry.path().filename().string());
    CHECK(slurp(entry.path()) == slurp(dir.path() / "haswell" / entry.path().filename()));
  }
  CHECK(files >= 8);
}

TEST_CASE("OTEC_GEMM_KERNELS names a kernel set this CPU runs, or the command stops with status 2", "[cpu][cli]") {
  otec::test::TempDir dir;
  const std::string smoke = std::string(OTEC_SOURCE_DIR) + "/configs/smoke.yaml";
  const std::string train = std::string(OTEC_CRL_BIN) + " -q train " + smoke + " --methods ppo --seeds 1 --out ";
  otec::test::expect_input_error(run_shell("OTEC_GEMM_KERNELS=avx1024 " + train + dir.file("bad")),
                                 "OTEC_GEMM_KERNELS=avx1024: not one of auto, scalar, avx2, avx512");
  CHECK_FALSE(std::filesystem::exists(dir.path() / "bad"));
  // The scalar set runs anywhere and gives the same bytes as the automatic choice.
  REQUIRE(run_shell("OTEC_GEMM_KERNELS=scalar " + train + dir.file("scalar")).status == 0);
  REQUIRE(run_cli("-q train " + smoke + " --methods ppo --seeds 1 --out " + dir.file("auto")).status == 0);
  CHECK(slurp(dir.path() / "scalar/rewards.csv") == slurp(dir.path() / "auto/rewards.csv"));
  CHECK(slurp(dir.path() / "scalar/learning_curves.csv") == slurp(dir.path() / "auto/learning_curves.csv"));
  CHECK(slurp(dir.path() / "scalar/machine.yaml").find("gemm_kernels: scalar") != std::string::npos);
}
