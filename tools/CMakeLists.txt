# Command-line programs. Each tools/<name>.cpp with a main() becomes a program;
# only those that include the engine link it (genmodes links it for
# augmentation from a scene).
file(GLOB TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${TOOL_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE fmbd_modes CLI11::CLI11 nlohmann_json::nlohmann_json)
  target_compile_definitions(${name} PRIVATE FMBD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  file(READ ${src} body)
  if(TARGET fmbd_multibody AND body MATCHES "#include \"multibody/")
    target_link_libraries(${name} PRIVATE fmbd_multibody)
  endif()
endforeach()
