# One GoogleTest program per test file, folders mirroring the libraries.
include(GoogleTest)
file(GLOB_RECURSE TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE fmbd_modes GTest::gtest GTest::gtest_main GTest::gmock)
  fmbd_include_view(${name} PRIVATE tests tools)
  # Only the multibody, scene and tool tests link the engine (fem and modes tests stay independent of it).
  if(TARGET fmbd_scene AND (src MATCHES "/tests/(multibody|scene|tools)/"))
    target_link_libraries(${name} PRIVATE fmbd_scene)
  endif()
  target_compile_definitions(${name} PRIVATE FMBD_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FMBD_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_BINARY_DIR} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
# stiff_report writes the report of the stiff and extreme cases that the
# stiff_*_test programs check (same models, tests/multibody/stiff_cases.hpp).
if(TARGET fmbd_multibody)
  add_executable(stiff_report ${CMAKE_CURRENT_SOURCE_DIR}/multibody/stiff_report.cpp)
  target_link_libraries(stiff_report PRIVATE fmbd_scene fmbd_modes CLI11::CLI11)
  fmbd_include_view(stiff_report PRIVATE tests tools)
  target_compile_definitions(stiff_report PRIVATE FMBD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
# The layering is enforced by the include views (CMakeLists.txt): a source that
# sees what the engine sees cannot include fem/. Each probe is built only by its
# test (EXCLUDE_FROM_ALL); the control probe shows the settings themselves work.
if(TARGET fmbd_multibody)
  foreach(probe multibody_includes_fem multibody_includes_scene multibody_includes_modal_file)
    add_library(${probe} OBJECT EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/layering/${probe}.cpp)
    target_link_libraries(${probe} PRIVATE fmbd_multibody)
    add_test(NAME layering.${probe} COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target ${probe})
    set_tests_properties(layering.${probe} PROPERTIES RESOURCE_LOCK build_tree TIMEOUT 300)
  endforeach()
  set_tests_properties(layering.multibody_includes_fem PROPERTIES
                       PASS_REGULAR_EXPRESSION "fem/mesh.hpp: No such file or directory")
  set_tests_properties(layering.multibody_includes_scene PROPERTIES
                       PASS_REGULAR_EXPRESSION "scene/scene.hpp: No such file or directory")
endif()
# Tool smoke tests on tiny inputs live in tests/tools/CMakeLists.txt when present.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/CMakeLists.txt)
  add_subdirectory(tools)
endif()
# The Python module's pytest files and examples (tests/python/CMakeLists.txt).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()
