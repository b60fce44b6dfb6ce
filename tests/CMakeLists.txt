# GoogleTest suite: one binary per libsrc concern, plus end-to-end application tests.
# Physics tests link only pendular; io and application tests link pendularIO.
function(pendular_add_test_binary name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main pendular_warnings
                        pendular_optimise)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  target_compile_definitions(${name} PRIVATE PENDULAR_BIN_DIR="${PROJECT_BINARY_DIR}/bin"
                             PENDULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(neighbour)
add_subdirectory(contact)
add_subdirectory(transfer)
add_subdirectory(solver)
add_subdirectory(setup)
add_subdirectory(measure)
add_subdirectory(boundary)
add_subdirectory(io)
add_subdirectory(applications)
add_subdirectory(utilities)
add_subdirectory(tutorials)
add_subdirectory(install)
