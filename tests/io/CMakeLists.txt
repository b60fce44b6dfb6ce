# Tests of io.
pendular_add_test_binary(ioTests
  SOURCES
    ApplicationTest.cpp
    CaseDictionaryTest.cpp
    CommandLineTest.cpp
    SeriesWriterTest.cpp
    SummaryWriterTest.cpp
  LIBS pendularIO GTest::gmock)
