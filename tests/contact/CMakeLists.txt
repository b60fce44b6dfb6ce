# Tests of contact.
pendular_add_test_binary(contactTests
  SOURCES
    ContactLaneTest.cpp
    ContactModelRegistryTest.cpp
    ContactParametersTest.cpp
    HertzMindlinTest.cpp
    LinearSpringDashpotTest.cpp
    TangentialResetTest.cpp
  LIBS pendular::pendular)
# The test-only third law, in a binary of its own: it runs through the solver's pair loop,
# instantiated in ThirdContactLawTest.cpp with the flags and instruction set of libsrc/solver.
pendular_add_test_binary(contactLawTests
  SOURCES
    ConstantDashpot.cpp
    ThirdContactLawTest.cpp
  LIBS pendular::pendular pendular_optimise)
set_source_files_properties(ThirdContactLawTest.cpp PROPERTIES COMPILE_OPTIONS
                            "-fno-math-errno;-fno-trapping-math")
