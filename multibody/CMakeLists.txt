# multibody: the articulated flexible multibody engine. Reads modal files through modes/modal_file.hpp only.
file(GLOB MB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(MB_SOURCES)
  add_library(fmbd_multibody ${MB_SOURCES})
  target_include_directories(fmbd_multibody PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(fmbd_multibody PUBLIC fmbd_modes Eigen3::Eigen yaml-cpp)
endif()
