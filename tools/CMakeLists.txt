# Command-line programs. Each tools/<name>.cpp with a main() becomes a program;
# the ones listed here link the engine as well (genmodes for augmentation from
# a scene), the rest only the FE and modal libraries.
set(FMBD_ENGINE_TOOLS first_order_study genmodes mbrun mbsweep srms_compare)
# The genmodes pipeline, shared by the genmodes program and the Python module.
add_library(fmbd_genmodes_run STATIC ${CMAKE_CURRENT_SOURCE_DIR}/lib/genmodes_run.cpp)
set_target_properties(fmbd_genmodes_run PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(fmbd_genmodes_run PUBLIC fmbd_modes fmbd_scene nlohmann_json::nlohmann_json)
fmbd_include_view(fmbd_genmodes_run PUBLIC tools)
file(GLOB TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${TOOL_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE fmbd_modes CLI11::CLI11 nlohmann_json::nlohmann_json)
  fmbd_include_view(${name} PRIVATE tools)
  target_compile_definitions(${name} PRIVATE FMBD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(name IN_LIST FMBD_ENGINE_TOOLS)
    if(NOT TARGET fmbd_multibody)
      message(FATAL_ERROR "tools/${name} needs the engine library fmbd_multibody")
    endif()
    target_link_libraries(${name} PRIVATE fmbd_scene)
  endif()
  if(name STREQUAL genmodes)
    target_link_libraries(${name} PRIVATE fmbd_genmodes_run)
  endif()
endforeach()
if(TARGET fmbd_fem_slepc)
  target_link_libraries(genmodes PRIVATE fmbd_fem_slepc)  # genmodes --backend slepc
endif()
