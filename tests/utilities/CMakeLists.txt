# Tests of the utilities: timeSeries and plotSeries run end to end on small series, the
# io::SeriesReader they share, and the output format of benchmarkShear (no timings).
pendular_add_test_binary(utilitiesTests
  SOURCES BenchmarkShearTest.cpp PlotSeriesTest.cpp SeriesReaderTest.cpp TimeSeriesTest.cpp
  LIBS pendular::pendularIO)
add_dependencies(utilitiesTests timeSeries plotSeries benchmarkShear)
