cmake_minimum_required(VERSION 3.25)
project(otec-crl VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(OTEC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (scripts/test.sh --sanitize)" OFF)
option(OTEC_FUZZ "Build the libFuzzer targets with clang (scripts/fuzz.sh)" OFF)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
if(OTEC_SANITIZE OR OTEC_FUZZ)
  set(CMAKE_CXX_FLAGS_RELEASE "-O1 -DNDEBUG")  # fast enough to run the suite, still precise reports
endif()

# The default build is the reference build: one instruction-set level, so that the binary and
# its results are the same on every x86-64 machine of that level (docs/development.md), with
# the GEMM kernels chosen at run time (AVX-512 or AVX2, the same floats). OTEC_NATIVE=ON
# compiles for this machine's CPU instead: its results are its own (the byte tests then compare
# statistically).
option(OTEC_NATIVE "Compile for this machine's CPU (-march=native) instead of the portable reference build" OFF)
set(OTEC_PORTABLE_ARCH x86-64-v3 CACHE STRING "-march of the portable build (OTEC_NATIVE=OFF)")
option(OTEC_WERROR "Treat compiler warnings as errors" OFF)
option(OTEC_TESTS "Build the Catch2 test suite" ON)
option(OTEC_BENCHMARKS "Build the Google Benchmark targets" ON)
option(OTEC_PYTHON "Build the Python module otec_crl when pybind11, Python and numpy are found" ON)
# Debian's interpreter, whose python3-numpy the module is built against (not a PATH python).
set(OTEC_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the module otec_crl is built for")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(netCDF REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)

add_library(otec_warnings INTERFACE)
target_compile_options(otec_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${OTEC_WERROR}>:-Werror>)
# GCC 12 reports false positives inside system headers at -O3: -Wrestrict in std::string
# (GCC bug 105651) and -Wmaybe-uninitialized in the AVX-512 intrinsics Eigen uses (GCC bug 105593).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(otec_warnings INTERFACE -Wno-restrict -Wno-maybe-uninitialized)
endif()
if(OTEC_NATIVE)
  set(OTEC_BUILD_LEVEL native)
  target_compile_options(otec_warnings INTERFACE -march=native)
else()
  set(OTEC_BUILD_LEVEL ${OTEC_PORTABLE_ARCH})
  # No FMA contraction by the compiler: a fused multiply-add happens where the code asks for one.
  target_compile_options(otec_warnings INTERFACE -march=${OTEC_PORTABLE_ARCH} -ffp-contract=off)
  # Eigen sizes its GEMM blocks (and so the order of its sums) from the cache sizes CPUID
  # reports, which differ between machines and VMs of one level: fix them instead.
  target_compile_definitions(otec_warnings INTERFACE EIGEN_NO_CPUID EIGEN_DEFAULT_L1_CACHE_SIZE=32768
                                                     EIGEN_DEFAULT_L2_CACHE_SIZE=1048576 EIGEN_DEFAULT_L3_CACHE_SIZE=33554432)
endif()
# Eigen's fast √ (and 1/√) starts from the CPU's rsqrt estimate, whose bits differ between
# processor designs (Intel's and AMD's tables are not the same): exact IEEE √ instead.
target_compile_definitions(otec_warnings INTERFACE EIGEN_FAST_MATH=0)
# Whether this build makes the committed results' bytes: the portable x86-64-v3 build at -O3 by
# GCC 12 (the compiler decides what it inlines and folds). Other builds compare statistically.
set(OTEC_REFERENCE_BUILD OFF)
if(NOT OTEC_NATIVE AND OTEC_PORTABLE_ARCH STREQUAL "x86-64-v3" AND NOT OTEC_SANITIZE AND NOT OTEC_FUZZ
   AND CMAKE_BUILD_TYPE STREQUAL "Release" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU"
   AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12 AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13
   AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set(OTEC_REFERENCE_BUILD ON)
endif()
set(OTEC_SANITIZE_NOTE "")
if(OTEC_SANITIZE OR OTEC_FUZZ)
  set(OTEC_SANITIZE_NOTE ", sanitizers at -O1")
endif()
# Why a build cannot reproduce the committed bytes, in one line (empty for the reference build).
set(OTEC_NOT_REFERENCE_BECAUSE "")
if(NOT OTEC_REFERENCE_BUILD)
  set(OTEC_NOT_REFERENCE_BECAUSE "this build (${OTEC_BUILD_LEVEL}, ${CMAKE_BUILD_TYPE}, ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}, ${CMAKE_SYSTEM_PROCESSOR}${OTEC_SANITIZE_NOTE}) is not the reference build that made results/ (x86-64-v3, Release, GNU 12, x86_64)")
endif()
if(OTEC_FUZZ)
  # Every object is instrumented for coverage and the sanitizers; the fuzz targets add the driver.
  set(OTEC_SANITIZE_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                          -fno-omit-frame-pointer)
  target_compile_options(otec_warnings INTERFACE ${OTEC_SANITIZE_FLAGS} -g)
  target_link_options(otec_warnings INTERFACE -fsanitize=address,undefined)
elseif(OTEC_SANITIZE)
  set(OTEC_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_compile_options(otec_warnings INTERFACE ${OTEC_SANITIZE_FLAGS} -g)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # At -O1 the same GCC bug (105593) reports the AVX-512 intrinsics as -Wuninitialized.
    target_compile_options(otec_warnings INTERFACE -Wno-uninitialized)
  endif()
  target_link_options(otec_warnings INTERFACE ${OTEC_SANITIZE_FLAGS})
endif()

file(GLOB_RECURSE OTEC_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/core/*.cpp)
# The GEMM kernel sets: each compiled for its instruction set whatever the build's level, and
# called only where the CPU has it (core/nn/gemm.cpp).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(${CMAKE_SOURCE_DIR}/core/nn/gemm_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  set_source_files_properties(${CMAKE_SOURCE_DIR}/core/nn/gemm_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f")
endif()
# core/ as one static library, compiled once for the CLI, the tests, the benchmarks and the
# Python module: position-independent so that the module (a shared object) can link it too.
# -fno-semantic-interposition lets GCC still inline and call directly within the library, as
# it does without -fPIC (no symbol of core/ is meant to be replaced at load time).
add_library(otec_core STATIC ${OTEC_CORE_SOURCES})
set_target_properties(otec_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(otec_core PRIVATE -fno-semantic-interposition)
target_include_directories(otec_core PUBLIC ${CMAKE_SOURCE_DIR})
# Each run is single-threaded; runs are parallel. Eigen must not spawn threads of its own.
# EIGEN_RUNTIME_NO_MALLOC lets a test forbid heap allocation inside the update loop; the
# stack limit lets Eigen's GEMM keep its packing buffers (≤ 1 MiB) on the stack.
target_compile_definitions(otec_core PUBLIC EIGEN_DONT_PARALLELIZE EIGEN_RUNTIME_NO_MALLOC
                                            EIGEN_STACK_ALLOCATION_LIMIT=1048576 OTEC_VERSION="${PROJECT_VERSION}")
target_compile_definitions(otec_core PRIVATE OTEC_BUILD_LEVEL="${OTEC_BUILD_LEVEL}"
                                             OTEC_BUILD_FLAGS="${CMAKE_CXX_FLAGS_RELEASE}"
                                             OTEC_REFERENCE_BUILD=$<BOOL:${OTEC_REFERENCE_BUILD}>)
target_link_libraries(otec_core PUBLIC Eigen3::Eigen netCDF::netcdf spdlog::spdlog yaml-cpp otec_warnings)

file(GLOB OTEC_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/*.cpp)
add_executable(otec-crl ${OTEC_APP_SOURCES})
target_link_libraries(otec-crl PRIVATE otec_core CLI11::CLI11)

# The second front-end: the Python module (app/python). It is skipped, with the reason, when
# its packages are missing or under the sanitizers (python3 would need their runtime preloaded).
set(OTEC_PYTHON_MODULE OFF)
if(NOT OTEC_PYTHON)
  message(STATUS "otec-crl: Python module otec_crl not built (OTEC_PYTHON=OFF)")
elseif(OTEC_SANITIZE OR OTEC_FUZZ)
  message(STATUS "otec-crl: Python module otec_crl not built under the sanitizers")
else()
  set(Python3_EXECUTABLE ${OTEC_PYTHON_EXECUTABLE})
  find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
  find_package(pybind11 CONFIG QUIET)
  if(Python3_FOUND AND Python3_NumPy_FOUND AND pybind11_FOUND)
    add_subdirectory(app/python)
    set(OTEC_PYTHON_MODULE ON)
  else()
    message(STATUS "otec-crl: Python module otec_crl not built: needs ${OTEC_PYTHON_EXECUTABLE} with its headers "
                   "and numpy, and pybind11 (scripts/setup.sh installs python3-dev python3-numpy pybind11-dev)")
  endif()
endif()

if(OTEC_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OTEC_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(OTEC_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
