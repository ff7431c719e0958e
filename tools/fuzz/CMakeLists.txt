# The fuzz harnesses, one per *_fuzz.cpp, built one of two ways:
# - FMBD_BUILD_FUZZERS=ON (clang only; tools/fuzz/run configures such a build,
#   the libraries instrumented by -fsanitize=fuzzer-no-link,address):
#   libFuzzer programs <name>;
# - otherwise, with the tests: <name>_replay, the harness with replay_main.cpp
#   (any compiler, the normal libraries), and a ctest case fuzz_replay.<harness>
#   that runs it once over the committed corpus tests/fuzz/<harness>/.
file(GLOB FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(src ${FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX REPLACE "_fuzz$" "" harness ${name})
  if(FMBD_BUILD_FUZZERS)
    add_executable(${name} ${src})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address)
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address)
  else()
    set(name ${name}_replay)
    add_executable(${name} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp)
    add_test(NAME fuzz_replay.${harness} COMMAND ${name} ${PROJECT_SOURCE_DIR}/tests/fuzz/${harness})
    set_tests_properties(fuzz_replay.${harness} PROPERTIES TIMEOUT 120
                         ENVIRONMENT "FMBD_FUZZ_DATA=${PROJECT_SOURCE_DIR}/tests/fuzz")
  endif()
  target_link_libraries(${name} PRIVATE fmbd_scene fmbd_modes)
  fmbd_include_view(${name} PRIVATE tools)
  target_compile_definitions(${name} PRIVATE FMBD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# Build cost of the instrumented build (about an hour on 2 shared cores when
# everything was instrumented at -O2 -g): the readers the harnesses exercise
# (core, modes' readers, the scene parser and system builder) keep the
# instrumentation; the numerics no harness should reach (elements, meshing,
# eigensolvers, modal integrals, integrators, dynamics) are compiled at -O0
# without it. A harness that strays into them is still caught by a timeout.
if(FMBD_BUILD_FUZZERS)
  set(plain -O0 -fno-sanitize=fuzzer-no-link,address)
  target_compile_options(fmbd_fem PRIVATE ${plain})
  foreach(f geometric_stiffness_cases.cpp mode_set.cpp modal_integrals.cpp)
    set_source_files_properties(${PROJECT_SOURCE_DIR}/modes/${f} DIRECTORY ${PROJECT_SOURCE_DIR}/modes
                                PROPERTIES COMPILE_OPTIONS "${plain}")
  endforeach()
  file(GLOB multibody_sources ${PROJECT_SOURCE_DIR}/multibody/*.cpp)
  foreach(f ${multibody_sources})
    if(NOT f MATCHES "/(scene|system|profiles|mode_cut)\\.cpp$")
      set_source_files_properties(${f} DIRECTORY ${PROJECT_SOURCE_DIR}/multibody PROPERTIES COMPILE_OPTIONS "${plain}")
    endif()
  endforeach()
endif()
