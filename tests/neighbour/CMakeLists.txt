# Tests of neighbour. Registered twice: with 1 and with 2 OpenMP threads (PENDULAR_TEST_THREADS;
# the second set carries the label threads2 and runs alone, see tests/solver/CMakeLists.txt).
pendular_add_test_binary(neighbourTests SOURCES VerletListTest.cpp LIBS pendular::pendular)
gtest_discover_tests(neighbourTests TEST_PREFIX "neighbourTests.threads2." DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT PENDULAR_TEST_THREADS=2 RUN_SERIAL TRUE LABELS threads2)
