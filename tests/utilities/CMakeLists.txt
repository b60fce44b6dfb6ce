# Tests of the utilities: timeSeries, plotSeries, plotSweep and collapseFit run end to end on
# small series and sweep tables, and the output format of benchmarkShear (no timings).
pendular_add_test_binary(utilitiesTests
  SOURCES BenchmarkShearTest.cpp CollapseFitTest.cpp PlotSeriesTest.cpp PlotSweepTest.cpp
          TimeSeriesTest.cpp
  LIBS pendular::pendularIO)
add_dependencies(utilitiesTests timeSeries plotSeries plotSweep collapseFit benchmarkShear)
