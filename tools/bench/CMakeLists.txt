# Benchmarks (Google Benchmark), never run as tests. As in tools/, the ones
# listed here link the engine as well.
set(FMBD_ENGINE_BENCHES mb_bench)
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE fmbd_modes benchmark::benchmark CLI11::CLI11)
  fmbd_include_view(${name} PRIVATE tools)
  if(TARGET fmbd_multibody AND name IN_LIST FMBD_ENGINE_BENCHES)
    target_link_libraries(${name} PRIVATE fmbd_multibody)
  endif()
endforeach()
# The 3-D elasticity reference of the issue-13 tube against its closed forms
# (torsion, Lame, rigid motions, the thick ring's Bessel frequency equation) on
# coarse meshes, a few seconds; run with the Python the module is built for
# (Debian's, with numpy), skipped (77) where scipy is not installed.
if(FMBD_PYTHON_EXECUTABLE)
  add_test(NAME bench.tube_harmonic_3d_check
           COMMAND ${FMBD_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tube_harmonic_3d.py check)
  set_tests_properties(bench.tube_harmonic_3d_check PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()
