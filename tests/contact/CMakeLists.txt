# Tests of contact.
pendular_add_test_binary(contactTests
  SOURCES
    ContactParametersTest.cpp
    LinearSpringDashpotTest.cpp
  LIBS pendular::pendular)
