# libFuzzer targets (scripts/fuzz.sh): clang with -fsanitize=fuzzer,address,undefined.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "OTEC_FUZZ needs clang (CXX=clang++); scripts/fuzz.sh sets it up")
endif()
foreach(target fuzz_config fuzz_netcdf)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE otec_core)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
