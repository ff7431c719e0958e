# The Python module's tests (pytest, Debian's python3-pytest) and the examples
# of examples/python, as CTest cases: each runs with the built module on
# PYTHONPATH and the tool programs named in the environment.
if(NOT TARGET fmbd_python OR NOT TARGET mbrun OR NOT TARGET genmodes)
  return()
endif()
set(py_env "PYTHONPATH=${FMBD_PYTHON_MODULE_DIR}" "FMBD_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
           "FMBD_TEST_OUTPUT=${CMAKE_CURRENT_BINARY_DIR}/out" "FMBD_MBRUN=$<TARGET_FILE:mbrun>"
           "FMBD_GENMODES=$<TARGET_FILE:genmodes>" "MPLBACKEND=Agg")
file(GLOB PY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(t ${PY_TESTS})
  get_filename_component(name ${t} NAME_WE)
  add_test(NAME python.${name}
           COMMAND ${FMBD_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${py_env}" TIMEOUT 300)
endforeach()
# The examples write their plots under the build folder (the committed PNGs
# in examples/python are what they made there).
file(GLOB PY_EXAMPLES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/python/*.py)
foreach(e ${PY_EXAMPLES})
  get_filename_component(name ${e} NAME_WE)
  add_test(NAME python.example.${name}
           COMMAND ${FMBD_PYTHON_EXECUTABLE} ${e} --output ${CMAKE_CURRENT_BINARY_DIR}/examples
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.example.${name} PROPERTIES ENVIRONMENT "${py_env}" TIMEOUT 300)
endforeach()
