# One GoogleTest program per test file, folders mirroring the libraries.
include(GoogleTest)
file(GLOB_RECURSE TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE fmbd_modes GTest::gtest GTest::gtest_main GTest::gmock)
  # Only the multibody and tool tests link the engine (fem and modes tests stay independent of it).
  if(TARGET fmbd_multibody AND (src MATCHES "/tests/multibody/" OR src MATCHES "/tests/tools/"))
    target_link_libraries(${name} PRIVATE fmbd_multibody)
  endif()
  target_compile_definitions(${name} PRIVATE FMBD_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FMBD_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_BINARY_DIR} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
# Tool smoke tests on tiny inputs live in tests/tools/CMakeLists.txt when present.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/CMakeLists.txt)
  add_subdirectory(tools)
endif()
# The Python module's pytest files and examples (tests/python/CMakeLists.txt).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()
