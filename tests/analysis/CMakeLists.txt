# Tests of analysis: the collapse and power-law fits on synthetic maps with known parameters.
pendular_add_test_binary(analysisTests
  SOURCES CollapseFitTest.cpp PowerLawFitTest.cpp
  LIBS pendularAnalysis)
