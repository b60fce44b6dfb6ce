# Tests of the utilities: timeSeries, plotSeries, plotSweep and collapseFit run end to end on
# small series and sweep tables, lammpsToVTK on small dumps, and the output format of benchmarkShear (no timings).
pendular_add_test_binary(utilitiesTests
  SOURCES BenchmarkShearTest.cpp CollapseFitTest.cpp LammpsToVtkTest.cpp PlotSeriesTest.cpp
          PlotSweepTest.cpp TimeSeriesTest.cpp
  LIBS pendular::pendularIO)
# LammpsToVtkTest reads the snapshots back with VTK's own readers.
target_link_libraries(utilitiesTests PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
add_dependencies(utilitiesTests timeSeries plotSeries plotSweep collapseFit benchmarkShear
                 lammpsToVTK)
