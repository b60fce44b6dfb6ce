# Tests of core.
pendular_add_test_binary(coreTests SOURCES LeesEdwardsBoxTest.cpp ParticlesTest.cpp LIBS pendular)
