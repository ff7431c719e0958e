# multibody: the articulated flexible multibody engine. It links the modal-file
# library (fmbd_modal), not fem: an include of fem/ does not compile here.
# Time integration by SUNDIALS (Debian libsundials-dev 6.x: CVODE, ARKODE, serial N_Vector, dense solver).
find_path(SUNDIALS_INCLUDE_DIR cvode/cvode.h REQUIRED)
foreach(lib sundials_cvode sundials_arkode sundials_nvecserial sundials_sunlinsoldense sundials_sunmatrixdense)
  find_library(${lib}_LIBRARY ${lib} REQUIRED)
  list(APPEND SUNDIALS_LIBRARIES ${${lib}_LIBRARY})
endforeach()

file(GLOB MB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(MB_SOURCES)
  add_library(fmbd_multibody ${MB_SOURCES})
  fmbd_include_view(fmbd_multibody PUBLIC multibody)
  target_include_directories(fmbd_multibody PRIVATE ${SUNDIALS_INCLUDE_DIR})
  target_link_libraries(fmbd_multibody PUBLIC fmbd_modal Eigen3::Eigen PRIVATE ${SUNDIALS_LIBRARIES})
endif()
