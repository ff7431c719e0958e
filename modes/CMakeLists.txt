# modes: component spec, mode sets, modal integrals and the modal file.
# fmbd_modal is the modal file alone (reader, writer, layout, validation, the
# cut to a mode count, the mode-view file): it does not depend on fem, and it is all of modes that
# the engine links. fmbd_modes is the rest, the FE side of a mode set.
set(MODAL_FILE_SOURCES modal_file.cpp modal_layout.cpp modal_validate.cpp mode_cut.cpp mode_views.cpp)
list(TRANSFORM MODAL_FILE_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
add_library(fmbd_modal ${MODAL_FILE_SOURCES})
fmbd_include_view(fmbd_modal PUBLIC modes)
target_link_libraries(fmbd_modal PUBLIC fmbd_core Eigen3::Eigen)

file(GLOB MODES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM MODES_SOURCES ${MODAL_FILE_SOURCES})
add_library(fmbd_modes ${MODES_SOURCES})
target_link_libraries(fmbd_modes PUBLIC fmbd_modal fmbd_fem Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json OpenSSL::Crypto)
