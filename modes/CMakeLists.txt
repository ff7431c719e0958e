# modes: component spec, mode sets, modal integrals and the modal file (the one reader/writer).
file(GLOB MODES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fmbd_modes ${MODES_SOURCES})
target_include_directories(fmbd_modes PUBLIC ${PROJECT_SOURCE_DIR} ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(fmbd_modes PUBLIC fmbd_fem Eigen3::Eigen ${HDF5_C_LIBRARIES} ${HDF5_LIBRARIES} yaml-cpp nlohmann_json::nlohmann_json OpenSSL::Crypto)
target_compile_definitions(fmbd_modes PUBLIC ${HDF5_DEFINITIONS})
