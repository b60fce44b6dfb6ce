# Tests of boundary.
pendular_add_test_binary(boundaryTests SOURCES FixedLayersTest.cpp LIBS pendular::pendular)
