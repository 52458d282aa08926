# The machine and build that wrote this folder. The reference build gives the same bytes on
# every x86-64-v3 CPU whichever GEMM kernels it picks; other builds round differently.
cpu: "AMD EPYC"  # /proc/cpuinfo's model name
cpu_features: "avx2 fma avx512f"  # of those the kernels choose by
build_level: x86-64-v3  # -march of the build
reference_build: true  # the portable x86-64-v3 Release build by GCC 12 that made results/
gemm_kernels: avx512  # the kernel set that ran
compiler: "GCC 12.2.0"
flags: "-O3 -DNDEBUG"
eigen: 3.4.0
otec_crl: 0.1.0
