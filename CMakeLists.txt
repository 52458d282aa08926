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

option(OTEC_NATIVE "Compile for this machine's CPU (-march=native); OFF: the portable build" ON)
# The portable build: one instruction-set level and no FMA contraction by the compiler, so the
# binary and its results are the same on every x86-64 machine of that level (docs/development.md).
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
  target_compile_options(otec_warnings INTERFACE -march=native)
else()
  target_compile_options(otec_warnings INTERFACE -march=${OTEC_PORTABLE_ARCH} -ffp-contract=off)
  # Eigen sizes its GEMM blocks (and so the order of its sums) from the cache sizes CPUID
  # reports, which differ between machines and VMs of one level: fix them instead.
  target_compile_definitions(otec_warnings INTERFACE EIGEN_NO_CPUID EIGEN_DEFAULT_L1_CACHE_SIZE=32768
                                                     EIGEN_DEFAULT_L2_CACHE_SIZE=1048576 EIGEN_DEFAULT_L3_CACHE_SIZE=33554432)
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
# core/ as a static library `name`; the Python module links a position-independent second copy.
function(otec_core_library name)
  add_library(${name} STATIC ${OTEC_CORE_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR})
  # Each run is single-threaded; runs are parallel. Eigen must not spawn threads of its own.
  # EIGEN_RUNTIME_NO_MALLOC lets a test forbid heap allocation inside the update loop; the
  # stack limit lets Eigen's GEMM keep its packing buffers (≤ 1 MiB) on the stack.
  target_compile_definitions(${name} PUBLIC EIGEN_DONT_PARALLELIZE EIGEN_RUNTIME_NO_MALLOC
                                            EIGEN_STACK_ALLOCATION_LIMIT=1048576 OTEC_VERSION="${PROJECT_VERSION}")
  target_link_libraries(${name} PUBLIC Eigen3::Eigen netCDF::netcdf spdlog::spdlog yaml-cpp otec_warnings)
endfunction()
otec_core_library(otec_core)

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
    # A shared object needs position-independent code, which costs the trainer ≈ 5 % (docs/performance.md):
    # the CLI, tests and benchmarks keep the first copy.
    otec_core_library(otec_core_pic)
    set_target_properties(otec_core_pic PROPERTIES POSITION_INDEPENDENT_CODE ON)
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
