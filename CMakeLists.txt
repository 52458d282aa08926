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

option(OTEC_NATIVE "Compile for this machine's CPU (-march=native)" ON)
option(OTEC_WERROR "Treat compiler warnings as errors" OFF)
option(OTEC_TESTS "Build the Catch2 test suite" ON)
option(OTEC_BENCHMARKS "Build the Google Benchmark targets" ON)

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
add_library(otec_core STATIC ${OTEC_CORE_SOURCES})
target_include_directories(otec_core PUBLIC ${CMAKE_SOURCE_DIR})
# Each run is single-threaded; runs are parallel. Eigen must not spawn threads of its own.
# EIGEN_RUNTIME_NO_MALLOC lets a test forbid heap allocation inside the update loop; the
# stack limit lets Eigen's GEMM keep its packing buffers (≤ 1 MiB) on the stack.
target_compile_definitions(otec_core PUBLIC EIGEN_DONT_PARALLELIZE EIGEN_RUNTIME_NO_MALLOC
                                            EIGEN_STACK_ALLOCATION_LIMIT=1048576 OTEC_VERSION="${PROJECT_VERSION}")
target_link_libraries(otec_core PUBLIC Eigen3::Eigen netCDF::netcdf spdlog::spdlog yaml-cpp otec_warnings)

file(GLOB OTEC_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/*.cpp)
add_executable(otec-crl ${OTEC_APP_SOURCES})
target_link_libraries(otec-crl PRIVATE otec_core CLI11::CLI11)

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
