# Tests of solver, registered in three sets (the binary is built as pendular_add_test_binary
# does, but registered here so that each set gets its own properties):
#  - solverTests.*          one thread (the default of DemSettings::threads);
#  - solverTests.Threads.*  tests that choose 1 and 2 threads themselves, run alone (RUN_SERIAL:
#                           a 2-thread team that shares 2 cores with another test waits at every
#                           barrier for a time slice, and the test takes minutes);
#  - solverTests.threads2.* the physics tests again with 2 threads (PENDULAR_TEST_THREADS=2,
#                           label threads2), also run alone.
add_executable(solverTests ContactBatchTest.cpp DemSolverTest.cpp InnerListTest.cpp
               NearPairCollectorTest.cpp PairScreeningTest.cpp RowBlocksTest.cpp ThreadsTest.cpp)
target_link_libraries(solverTests PRIVATE pendular::pendular GTest::gtest GTest::gtest_main
                      pendular_warnings)
target_include_directories(solverTests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
set_target_properties(solverTests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
target_compile_definitions(solverTests PRIVATE PENDULAR_BIN_DIR="${PROJECT_BINARY_DIR}/bin"
                           PENDULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(solverTests TEST_PREFIX "solverTests." TEST_FILTER "-Threads.*"
                     DISCOVERY_TIMEOUT 60)
gtest_discover_tests(solverTests TEST_PREFIX "solverTests." TEST_FILTER "Threads.*"
                     DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL TRUE)
# The unit tests of the pair loop's parts (ContactBatch, InnerList, NearPairCollector,
# PairScreening, RowBlocks) do not depend on the thread count and run once.
gtest_discover_tests(solverTests TEST_PREFIX "solverTests.threads2."
                     TEST_FILTER "-Threads.*:*ContactBatch*:InnerList.*:NearPairCollector.*:PairScreening.*:RowBlocks.*"
                     DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT PENDULAR_TEST_THREADS=2 RUN_SERIAL TRUE LABELS threads2)
