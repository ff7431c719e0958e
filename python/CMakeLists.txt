# The Python module fmbd (pybind11): genmodes, modal files, scenes, runs,
# linearisation and a step-wise simulator. Built into <build>/python, so that
#   PYTHONPATH=build/release/python python3 -c "import fmbd"
# works from the build tree; `cmake --install` puts it under
# <prefix>/${FMBD_PYTHON_INSTALL_DIR} (README "Python").
#
# Debian's pybind11-dev and python3-dev; the system interpreter by default
# (/usr/bin/python3 has Debian's NumPy, pytest and matplotlib, a PATH python3 of
# pyenv or a venv may not): give -DPython_EXECUTABLE=... for another one.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
if(FMBD_PYTHON STREQUAL ON)
  find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG REQUIRED)
else()
  find_package(Python 3.8 QUIET COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "fmbd Python module: not built (pybind11 or Python development files not found)")
  return()
endif()
message(STATUS "fmbd Python module: built for ${Python_EXECUTABLE} (pybind11 ${pybind11_VERSION})")

# The module is a shared object: the static libraries it links must be position independent.
set_target_properties(fmbd_core fmbd_fem fmbd_modal fmbd_modes fmbd_multibody fmbd_scene fmbd_genmodes_run
                      PROPERTIES POSITION_INDEPENDENT_CODE ON)

file(GLOB PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# Link-time optimised as pybind11 does by default, but by CMake's IPO
# (-flto=auto): pybind11's plain -flto makes GCC warn at every link that it
# compiles the LTO partitions serially.
pybind11_add_module(fmbd_python NO_EXTRAS ${PY_SOURCES})
set_target_properties(fmbd_python PROPERTIES INTERPROCEDURAL_OPTIMIZATION ON)
if(NOT CMAKE_BUILD_TYPE MATCHES "^(Debug|RelWithDebInfo)$")
  pybind11_strip(fmbd_python)
endif()
set_target_properties(fmbd_python PROPERTIES OUTPUT_NAME fmbd LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(fmbd_python PRIVATE fmbd_genmodes_run fmbd_scene fmbd_modes)
fmbd_include_view(fmbd_python PRIVATE python)
set(FMBD_PYTHON_MODULE_DIR ${CMAKE_CURRENT_BINARY_DIR} CACHE INTERNAL "folder of the built fmbd module")
set(FMBD_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "the Python the module is built for")

# Below the install prefix; put <prefix>/<this> on PYTHONPATH (Debian's
# python3 searches /usr/local/lib/python3.X/dist-packages: give that folder
# with -DFMBD_PYTHON_INSTALL_DIR=lib/python3.X/dist-packages and prefix /usr/local).
set(FMBD_PYTHON_INSTALL_DIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages
    CACHE STRING "install folder of the Python module, below the prefix")
install(TARGETS fmbd_python LIBRARY DESTINATION ${FMBD_PYTHON_INSTALL_DIR} COMPONENT python)
