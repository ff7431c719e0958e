# core: what every library shares -- the error vocabulary (errors.hpp), the
# validation rules of user input (validate.hpp) and the file promises
# (files.hpp: inputs never overwritten, temporaries, bounded text reads).
# Depends on nothing of ours; fem, modes and multibody link it.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fmbd_core ${CORE_SOURCES})
target_include_directories(fmbd_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fmbd_core PUBLIC yaml-cpp Eigen3::Eigen)
