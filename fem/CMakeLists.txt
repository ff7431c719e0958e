# fem: model, mesh input, elements, assembly, constraints, sparse eigen and static solves.
file(GLOB FEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fmbd_fem ${FEM_SOURCES})
fmbd_include_view(fmbd_fem PUBLIC fem)
# BLAS: fem/block_lanczos.cpp calls dgemm (CHOLMOD links it anyway).
find_package(BLAS REQUIRED)
target_link_libraries(fmbd_fem PUBLIC fmbd_core Eigen3::Eigen Spectra::Spectra SuiteSparse::CHOLMOD PRIVATE gmsh::gmsh
                      BLAS::BLAS)

# The distributed eigen backend (PETSc/SLEPc over MPI), only when found (top CMakeLists.txt).
if(FMBD_HAVE_SLEPC)
  file(GLOB FEM_SLEPC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/slepc/*.cpp)
  add_library(fmbd_fem_slepc ${FEM_SLEPC_SOURCES})
  target_link_libraries(fmbd_fem_slepc PUBLIC fmbd_fem PkgConfig::SLEPC MPI::MPI_C)
  target_compile_definitions(fmbd_fem_slepc PUBLIC FMBD_HAVE_SLEPC=1)
endif()
