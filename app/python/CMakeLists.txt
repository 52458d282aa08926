# The Python module otec_crl (docs/python.md): build/python/otec_crl/ holds the package and its
# extension, so `PYTHONPATH=build/python python3 -c "import otec_crl"` works from the build tree.
pybind11_add_module(otec_crl_core MODULE NO_EXTRAS python_module.cpp)
target_link_libraries(otec_crl_core PRIVATE otec_core)
set(OTEC_PYTHON_PACKAGE ${CMAKE_BINARY_DIR}/python/otec_crl)
set_target_properties(otec_crl_core PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${OTEC_PYTHON_PACKAGE})
# The pure-Python part, copied whenever it changes.
add_custom_command(OUTPUT ${OTEC_PYTHON_PACKAGE}/__init__.py
                   COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/otec_crl/__init__.py
                           ${OTEC_PYTHON_PACKAGE}/__init__.py
                   DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/otec_crl/__init__.py)
add_custom_target(otec_crl_python ALL DEPENDS ${OTEC_PYTHON_PACKAGE}/__init__.py otec_crl_core)
