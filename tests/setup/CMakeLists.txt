# Tests of setup.
pendular_add_test_binary(setupTests SOURCES RandomPackingTest.cpp OrderedChainTest.cpp LIBS pendular::pendular)
