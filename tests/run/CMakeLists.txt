# Tests of run: the drivers between a case and the physics (inputs, restart rules, bounds, plans).
pendular_add_test_binary(runTests
  SOURCES
    DivergenceGuardTest.cpp
    ParticleParametersTest.cpp
    RunInputsTest.cpp
    RunLoopTest.cpp
    RunPlanTest.cpp
    SeriesColumnsTest.cpp
    SeriesLayoutTest.cpp
    StopRequestTest.cpp
    ShearSetupTest.cpp
    SizeDistributionInputTest.cpp
    TransportTest.cpp
  LIBS pendular::pendularIO GTest::gmock)
target_include_directories(runTests PRIVATE ${PROJECT_SOURCE_DIR}/tests/io)
