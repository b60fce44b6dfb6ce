# Tests of solver.
pendular_add_test_binary(solverTests SOURCES DemSolverTest.cpp LIBS pendular)
