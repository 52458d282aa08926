find_package(Catch2 2 REQUIRED)
include(Catch)

file(GLOB OTEC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(otec_tests ${OTEC_TEST_SOURCES})
target_link_libraries(otec_tests PRIVATE otec_core Catch2::Catch2)
target_compile_definitions(otec_tests PRIVATE OTEC_CRL_BIN="$<TARGET_FILE:otec-crl>"
                                              OTEC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(otec_tests otec-crl)

# Tests tagged [long] (the paper-sized runs) get the ctest label `long`; scripts/test.sh skips
# them (-LE long), ctest --test-dir build -L long runs them.
# `-w NoTests` fails a ctest entry whose filter matches no test case (a name with ';' would be
# split by CMake and silently run nothing), so every registered test really runs.
catch_discover_tests(otec_tests TEST_SPEC "~[long]~[learning]~[paper]" EXTRA_ARGS -w NoTests)
# Learning-quality runs (seconds here, minutes under the sanitizers, which skip them: -LE learning).
catch_discover_tests(otec_tests TEST_SPEC "[learning]~[long]" EXTRA_ARGS -w NoTests PROPERTIES LABELS learning)
catch_discover_tests(otec_tests TEST_SPEC "[long]" TEST_PREFIX "long:" EXTRA_ARGS -w NoTests PROPERTIES LABELS long)
# configs/paper.yaml against the committed results/paper (bytes of the optimized build on this
# machine's CPU; the sanitizer build at -O1 rounds differently and skips it: -LE paper).
catch_discover_tests(otec_tests TEST_SPEC "[paper]~[long]" EXTRA_ARGS -w NoTests PROPERTIES LABELS paper)

# scripts/slurm_sweep.sh on a real single-node Slurm that the test starts and stops itself
# (label `slurm`); exit 77, shown by ctest as skipped, when Slurm is not installed.
add_test(NAME slurm:sweep_on_a_real_cluster
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/test_slurm_sweep.sh $<TARGET_FILE:otec-crl>)
set_tests_properties(slurm:sweep_on_a_real_cluster PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 900)
