# Tests of contact.
pendular_add_test_binary(contactTests
  SOURCES
    ContactLaneTest.cpp
    ContactParametersTest.cpp
    LinearSpringDashpotTest.cpp
  LIBS pendular::pendular)
