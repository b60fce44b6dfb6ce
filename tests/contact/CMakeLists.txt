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
