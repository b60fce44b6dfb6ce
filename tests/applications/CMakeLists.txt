# End-to-end tests: run the applications on tiny copies of the tutorials.
pendular_add_test_binary(applicationsTests
  SOURCES BinaryCollisionTest.cpp ShearFlowLiquidTest.cpp CaseErrorsTest.cpp StaticBedTest.cpp
          TransportTutorialsTest.cpp RestartTest.cpp SafeRunsTest.cpp RegimeMapTest.cpp
          SteadyStateRunTest.cpp OutputErrorsTest.cpp InputBoundsTest.cpp CaseCopyTest.cpp
          CaseFileTypesTest.cpp DivergenceTest.cpp
  LIBS pendular::pendularIO nlohmann_json::nlohmann_json)
add_dependencies(applicationsTests binaryCollision shearFlowLiquid shearFlowHeat staticBed
                 particlesToVTK regimeMap)

# The systematic hostile-input test (every key of io::KeyTable, sweepDict, the command line):
# a binary of its own, so that ctest -j runs it beside the others.
pendular_add_test_binary(hostileInputTests
  SOURCES HostileInputTest.cpp
  LIBS pendular::pendularIO nlohmann_json::nlohmann_json)
add_dependencies(hostileInputTests binaryCollision shearFlowLiquid shearFlowHeat staticBed
                 regimeMap)

# A disk that fills up during a run (a small tmpfs: root only, skipped otherwise).
add_test(NAME applications.fullDisk
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fullDisk.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR}/bin)
set_tests_properties(applications.fullDisk PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77
                     RUN_SERIAL TRUE)
