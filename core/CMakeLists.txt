# core: what every library shares -- the error vocabulary (errors.hpp), the
# validation rules of user input (validate.hpp), the file promises (files.hpp:
# inputs never overwritten, temporaries, bounded text reads) and the HDF5
# wrapper (hdf5_io.hpp). Depends on nothing of ours; every library links it.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fmbd_core ${CORE_SOURCES})
fmbd_include_view(fmbd_core PUBLIC core)
target_include_directories(fmbd_core PUBLIC ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(fmbd_core PUBLIC ${HDF5_DEFINITIONS})
target_link_libraries(fmbd_core PUBLIC yaml-cpp Eigen3::Eigen ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES})
