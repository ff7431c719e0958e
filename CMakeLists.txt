cmake_minimum_required(VERSION 3.22)
project(fmbd VERSION 0.1.0 LANGUAGES C CXX)

# Flexible multibody dynamics toolkit: FE component modes (fem, modes) and the
# multibody engine that consumes them (multibody). One library per folder,
# dependencies one way: core <- fem <- modes <- multibody (multibody never includes fem).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wno-deprecated-copy -Wno-class-memaccess)

option(FMBD_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FMBD_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# The Python module fmbd (python/): AUTO builds it when pybind11 and Python's
# development files are found, ON requires them, OFF skips it.
set(FMBD_PYTHON AUTO CACHE STRING "Build the Python module fmbd (AUTO, ON, OFF)")
set_property(CACHE FMBD_PYTHON PROPERTY STRINGS AUTO ON OFF)
option(FMBD_BUILD_FUZZERS "Build the libFuzzer harnesses (clang; see tools/fuzz/run)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)

# Spectra 1.0 is header-only; Debian ships its CMake config.
find_package(Spectra 1.0 QUIET)
if(NOT TARGET Spectra::Spectra)
  find_path(SPECTRA_INCLUDE_DIR Spectra/SymGEigsShiftSolver.h REQUIRED)
  add_library(Spectra::Spectra INTERFACE IMPORTED)
  target_include_directories(Spectra::Spectra INTERFACE ${SPECTRA_INCLUDE_DIR})
endif()

# CHOLMOD (SuiteSparse 5.x in Debian 12 has no CMake config).
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSE_CONFIG_LIBRARY suitesparseconfig REQUIRED)
add_library(SuiteSparse::CHOLMOD INTERFACE IMPORTED)
target_include_directories(SuiteSparse::CHOLMOD INTERFACE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(SuiteSparse::CHOLMOD INTERFACE ${CHOLMOD_LIBRARY} ${SUITESPARSE_CONFIG_LIBRARY})

# gmsh SDK (libgmsh-dev): the C++ API header gmsh.h.
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)
add_library(gmsh::gmsh INTERFACE IMPORTED)
target_include_directories(gmsh::gmsh INTERFACE ${GMSH_INCLUDE_DIR})
target_link_libraries(gmsh::gmsh INTERFACE ${GMSH_LIBRARY})

find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 of the sources of a modal file
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 QUIET)
if(NOT TARGET CLI11::CLI11)
  find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  target_include_directories(CLI11::CLI11 INTERFACE ${CLI11_INCLUDE_DIR})
endif()

# Optional distributed eigen backend (issue 18): PETSc/SLEPc (real scalars)
# with MUMPS over MPI, found by pkg-config (Debian: petsc-dev, slepc-dev).
# AUTO builds it when found; the default path (CHOLMOD, one machine) needs none of it.
set(FMBD_WITH_SLEPC AUTO CACHE STRING "Build the PETSc/SLEPc eigen backend: AUTO (when found), ON, OFF")
set(FMBD_HAVE_SLEPC OFF)
if(NOT FMBD_WITH_SLEPC STREQUAL "OFF")
  pkg_check_modules(SLEPC IMPORTED_TARGET SLEPc PETSc)
  find_package(MPI COMPONENTS C)
  if(SLEPC_FOUND AND MPI_C_FOUND)
    set(FMBD_HAVE_SLEPC ON)
    find_program(FMBD_MPIEXEC NAMES mpirun mpiexec)
    message(STATUS "fmbd: SLEPc eigen backend ON (SLEPc ${SLEPC_SLEPc_VERSION}, PETSc ${SLEPC_PETSc_VERSION}, "
                   "mpirun ${FMBD_MPIEXEC}): genmodes --backend slepc")
  elseif(FMBD_WITH_SLEPC STREQUAL "ON")
    message(FATAL_ERROR "fmbd: FMBD_WITH_SLEPC=ON but PETSc/SLEPc (pkg-config PETSc, SLEPc) or MPI was not found; "
                        "install petsc-dev slepc-dev (tools/setup-deps) or configure with -DFMBD_WITH_SLEPC=OFF")
  else()
    message(STATUS "fmbd: SLEPc eigen backend OFF (PETSc/SLEPc or MPI not found; petsc-dev slepc-dev enable it)")
  endif()
else()
  message(STATUS "fmbd: SLEPc eigen backend OFF (FMBD_WITH_SLEPC=OFF)")
endif()

# Each library sees only the folders it may include: its include directory is a
# view (build/include-view/<folder>/) holding one symlink to its own folder, and
# linking a library brings its view. multibody links the modal-file library, not
# fem, so an #include "fem/..." there fails to compile: the layering is enforced
# by the build, not by review. Tools and tests also see tools/ and tests/.
function(fmbd_include_view target scope)
  foreach(folder ${ARGN})
    set(view ${PROJECT_BINARY_DIR}/include-view/${folder})
    file(MAKE_DIRECTORY ${view})
    if(NOT EXISTS ${view}/${folder})
      file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${view}/${folder} SYMBOLIC)
    endif()
    target_include_directories(${target} ${scope} ${view})
  endforeach()
endfunction()
add_subdirectory(core)
add_subdirectory(fem)
add_subdirectory(modes)
add_subdirectory(multibody)
add_subdirectory(scene)
add_subdirectory(tools)
if(NOT FMBD_PYTHON STREQUAL OFF)
  add_subdirectory(python)
endif()
if(FMBD_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
# libFuzzer harnesses (FMBD_BUILD_FUZZERS), or their replay of the committed
# corpora as ctest cases (with the tests).
if(FMBD_BUILD_FUZZERS OR FMBD_BUILD_TESTS)
  add_subdirectory(tools/fuzz)
endif()
if(FMBD_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(tools/bench)
  endif()
endif()
