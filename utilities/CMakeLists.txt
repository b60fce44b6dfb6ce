# Utilities: post-processing tools and benchmarks, one folder each.
add_executable(benchmarkShear benchmarkShear/benchmarkShear.cpp)
target_link_libraries(benchmarkShear PRIVATE pendular::pendularIO Boost::program_options
                      pendular_warnings)

add_executable(timeSeries timeSeries/timeSeries.cpp)
target_link_libraries(timeSeries PRIVATE pendular::pendularIO Boost::program_options
                      pendular_warnings)

add_executable(plotSeries plotSeries/plotSeries.cpp)
target_link_libraries(plotSeries PRIVATE pendular::pendularIO Boost::program_options
                      pendular_warnings)

add_executable(plotSweep plotSweep/plotSweep.cpp)
target_link_libraries(plotSweep PRIVATE pendular::pendularIO Boost::program_options
                      pendular_warnings)

add_executable(collapseFit collapseFit/collapseFit.cpp)
target_link_libraries(collapseFit PRIVATE pendularAnalysis Boost::program_options pendular_warnings)

add_executable(particlesToVTK particlesToVTK/particlesToVTK.cpp)
target_link_libraries(particlesToVTK PRIVATE pendular::pendularIO pendular_warnings)

add_executable(lammpsToVTK lammpsToVTK/lammpsToVTK.cpp)
target_link_libraries(lammpsToVTK PRIVATE pendular::pendularIO Boost::program_options
                      pendular_warnings)

install(TARGETS benchmarkShear timeSeries plotSeries plotSweep collapseFit particlesToVTK lammpsToVTK
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
