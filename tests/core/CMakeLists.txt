# Tests of core.
pendular_add_test_binary(coreTests SOURCES BlockOutputTest.cpp CompensatedSumTest.cpp
                         LeesEdwardsBoxTest.cpp ModelRegistryTest.cpp ParticlesTest.cpp
                         LIBS pendular::pendular)
