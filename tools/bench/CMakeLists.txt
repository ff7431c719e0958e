# Benchmarks (Google Benchmark), never run as tests. As in tools/, only those
# that include the engine link it.
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE fmbd_modes benchmark::benchmark)
  fmbd_include_view(${name} PRIVATE tools)
  file(READ ${src} body)
  if(TARGET fmbd_multibody AND body MATCHES "#include \"multibody/")
    target_link_libraries(${name} PRIVATE fmbd_multibody)
  endif()
endforeach()
