# Tests of neighbour.
pendular_add_test_binary(neighbourTests SOURCES VerletListTest.cpp LIBS pendular)
