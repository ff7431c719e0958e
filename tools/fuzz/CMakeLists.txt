# libFuzzer harnesses (clang only; tools/fuzz/run configures a separate build
# with -DFMBD_BUILD_FUZZERS=ON and the libraries instrumented by
# -fsanitize=fuzzer-no-link,address). One program per *_fuzz.cpp.
file(GLOB FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(src ${FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE fmbd_multibody fmbd_modes)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address)
  target_compile_definitions(${name} PRIVATE FMBD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
