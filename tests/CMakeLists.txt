find_package(Catch2 2 REQUIRED)
include(Catch)

file(GLOB OTEC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(otec_tests ${OTEC_TEST_SOURCES})
target_link_libraries(otec_tests PRIVATE otec_core Catch2::Catch2)
target_compile_definitions(otec_tests PRIVATE OTEC_CRL_BIN="$<TARGET_FILE:otec-crl>"
                                              OTEC_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                              OTEC_REFERENCE_BUILD=$<BOOL:${OTEC_REFERENCE_BUILD}>
                                              OTEC_NOT_REFERENCE_BECAUSE="${OTEC_NOT_REFERENCE_BECAUSE}"
                                              OTEC_PYTHON="${OTEC_PYTHON_EXECUTABLE}")
add_dependencies(otec_tests otec-crl)
# The durability test's LD_PRELOAD spy on fsync (no sanitizer: it is loaded into otec-crl).
add_library(otec_fsync_spy MODULE fsync_spy.cpp)
target_link_libraries(otec_fsync_spy PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(otec_tests PRIVATE OTEC_FSYNC_SPY="$<TARGET_FILE:otec_fsync_spy>")
add_dependencies(otec_tests otec_fsync_spy)

# Tests tagged [long] (the paper-sized runs) get the ctest label `long`; scripts/test.sh skips
# them (-LE long), ctest --test-dir build -L long runs them.
# `-w NoTests` fails a ctest entry whose filter matches no test case (a name with ';' would be
# split by CMake and silently run nothing), so every registered test really runs.
catch_discover_tests(otec_tests TEST_SPEC "~[long]~[learning]~[paper]" EXTRA_ARGS -w NoTests)
# Learning-quality runs (seconds here, minutes under the sanitizers, which skip them: -LE learning).
# COST: the tests of tens of seconds start first, so that -j 2 ends on short ones, not on one of them.
catch_discover_tests(otec_tests TEST_SPEC "[learning]~[long]" EXTRA_ARGS -w NoTests PROPERTIES LABELS learning COST 50)
catch_discover_tests(otec_tests TEST_SPEC "[long]" TEST_PREFIX "long:" EXTRA_ARGS -w NoTests PROPERTIES LABELS long)
# The regenerated results against the committed results/ (label `paper`): byte for byte in
# the reference build, statistically in any other (tests/committed_results.hpp). The sanitizer
# build at -O1 skips them (-LE paper): minutes of training under ASan would test nothing new.
catch_discover_tests(otec_tests TEST_SPEC "[paper]~[long]" EXTRA_ARGS -w NoTests PROPERTIES LABELS paper COST 100)
if(NOT OTEC_REFERENCE_BUILD)
  message(STATUS "otec-crl: ${OTEC_NOT_REFERENCE_BECAUSE}: the tests compare results/ statistically")
endif()

# The documents against the code and the committed results: the results tables recomputed from
# results/*.csv, every relative link and anchor, the include order of core/'s folders.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME docs:tables_match_the_committed_csvs COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/check_doc_numbers.py)
  add_test(NAME docs:links_resolve COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/check_docs_links.py)
  add_test(NAME docs:include_order_of_the_folders COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/check_layers.py)
  set_tests_properties(docs:tables_match_the_committed_csvs docs:links_resolve docs:include_order_of_the_folders
                       PROPERTIES LABELS docs)
endif()

# scripts/slurm_sweep.sh on a real single-node Slurm that the test starts and stops itself
# (label `slurm`); exit 77, shown by ctest as skipped, when Slurm is not installed.
add_test(NAME slurm:sweep_on_a_real_cluster
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/test_slurm_sweep.sh $<TARGET_FILE:otec-crl>)
set_tests_properties(slurm:sweep_on_a_real_cluster PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 900 COST 100)

# The Python module (label python): its unit tests and scripts/python_parity.py, run with the
# build tree's package on PYTHONPATH. Without the module both report why and count as skipped.
if(OTEC_PYTHON_MODULE)
  set(OTEC_PYTHON_TEST_ENV "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "OTEC_CRL_BIN=$<TARGET_FILE:otec-crl>"
                           "OTEC_SOURCE_DIR=${CMAKE_SOURCE_DIR}" "OTEC_REFERENCE_BUILD=$<BOOL:${OTEC_REFERENCE_BUILD}>"
                           "OTEC_NOT_REFERENCE_BECAUSE=${OTEC_NOT_REFERENCE_BECAUSE}")
  add_test(NAME python:otec_crl_module COMMAND ${OTEC_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_otec_crl.py)
  # The parity script on the checkpoints of configs/paper.yaml's first seed (both methods).
  set(OTEC_PARITY_RUN ${CMAKE_CURRENT_BINARY_DIR}/python_parity_run)
  add_test(NAME python:train_parity_checkpoints
           COMMAND otec-crl -q train ${CMAKE_SOURCE_DIR}/configs/paper.yaml --seeds 42 --out ${OTEC_PARITY_RUN} --force)
  set_tests_properties(python:train_parity_checkpoints PROPERTIES FIXTURES_SETUP parity_checkpoints LABELS python)
  add_test(NAME python:parity_with_eval_and_the_cpp_env
           COMMAND ${OTEC_PYTHON_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/python_parity.py --build ${CMAKE_BINARY_DIR}
                   --checkpoints ${OTEC_PARITY_RUN}/checkpoints)
  # docs/python.md's example on the same checkpoints (the committed results/paper's seed 42 in
  # the reference build; in another, the number eval gives for them).
  add_test(NAME python:readme_example
           COMMAND ${OTEC_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_readme_example.py
                   ${OTEC_PARITY_RUN}/checkpoints)
  set_tests_properties(python:parity_with_eval_and_the_cpp_env python:readme_example
                       PROPERTIES FIXTURES_REQUIRED parity_checkpoints)
  set_tests_properties(python:otec_crl_module python:parity_with_eval_and_the_cpp_env python:readme_example
                       PROPERTIES ENVIRONMENT "${OTEC_PYTHON_TEST_ENV}" LABELS python)
else()
  foreach(name python:otec_crl_module python:parity_with_eval_and_the_cpp_env python:readme_example)
    add_test(NAME ${name} COMMAND sh -c "echo 'skipped: the Python module otec_crl is not built (see cmake: OTEC_PYTHON, pybind11-dev, python3-dev, python3-numpy; not under the sanitizers)'; exit 77")
    set_tests_properties(${name} PROPERTIES LABELS python SKIP_RETURN_CODE 77)
  endforeach()
endif()
