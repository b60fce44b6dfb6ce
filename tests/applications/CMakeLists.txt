# End-to-end tests: run the applications on tiny copies of the tutorials.
pendular_add_test_binary(applicationsTests
  SOURCES BinaryCollisionTest.cpp ShearFlowLiquidTest.cpp CaseErrorsTest.cpp StaticBedTest.cpp
          TransportTutorialsTest.cpp RestartTest.cpp
  LIBS pendular::pendularIO nlohmann_json::nlohmann_json)
add_dependencies(applicationsTests binaryCollision shearFlowLiquid shearFlowHeat staticBed
                 particlesToVTK)
