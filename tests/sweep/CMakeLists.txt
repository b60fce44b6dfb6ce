# Tests of sweep: the sweep description, its grid and point cases.
pendular_add_test_binary(sweepTests
  SOURCES SweepDictTest.cpp SweepPointTest.cpp PointRunnerTest.cpp
  LIBS pendularSweep GTest::gmock)
target_include_directories(sweepTests PRIVATE ${PROJECT_SOURCE_DIR}/tests/io)
