# fem: model, mesh input, elements, assembly, constraints, sparse eigen and static solves.
file(GLOB FEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fmbd_fem ${FEM_SOURCES})
fmbd_include_view(fmbd_fem PUBLIC fem)
target_link_libraries(fmbd_fem PUBLIC fmbd_core Eigen3::Eigen Spectra::Spectra SuiteSparse::CHOLMOD PRIVATE gmsh::gmsh)
