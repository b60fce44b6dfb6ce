# Tests of the utilities: timeSeries and plotSeries run end to end on small series, and the
# io::SeriesReader they share.
pendular_add_test_binary(utilitiesTests
  SOURCES PlotSeriesTest.cpp SeriesReaderTest.cpp TimeSeriesTest.cpp
  LIBS pendularIO)
add_dependencies(utilitiesTests timeSeries plotSeries)
