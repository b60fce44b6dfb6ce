# The libraries: pendular (physics, Eigen only), pendularIO (case files, VTK, HDF5, JSON) and
# pendularAnalysis (fits of post-processed results with Ceres Solver, for the utilities); and
# pendularSweep (libsrc/sweep, for regimeMap). Each concern folder adds its own explicit source
# list with target_sources. pendular and pendularIO are installed for other projects
# (find_package(pendular): pendular::pendular, pendular::pendularIO, also the names inside this
# tree); pendularAnalysis and pendularSweep only as the runtime of the installed tools; and
# pendularLammps (libsrc/lammps, with PENDULAR_LAMMPS) the styles of pendular-lammps.
add_library(pendular SHARED)
add_library(pendular::pendular ALIAS pendular)
target_include_directories(pendular PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${PENDULAR_INSTALL_INCLUDEDIR}>)
target_compile_features(pendular PUBLIC cxx_std_20)
target_link_libraries(pendular PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX
                      PRIVATE pendular_warnings pendular_optimise)

add_library(pendularIO SHARED)
add_library(pendular::pendularIO ALIAS pendularIO)
target_link_libraries(pendularIO PUBLIC pendular Boost::program_options nlohmann_json::nlohmann_json
                      PRIVATE pendular_warnings pendular_optimise)

# Ceres is private: the headers of analysis do not expose it, and it never enters pendular.
add_library(pendularAnalysis SHARED)
target_include_directories(pendularAnalysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pendularAnalysis PUBLIC pendular::pendularIO
                      PRIVATE Ceres::ceres pendular_warnings pendular_optimise)

add_subdirectory(core)
add_subdirectory(neighbour)
add_subdirectory(contact)
add_subdirectory(transfer)
add_subdirectory(cohesion)
add_subdirectory(boundary)
add_subdirectory(setup)
add_subdirectory(measure)
add_subdirectory(solver)
add_subdirectory(io)
add_subdirectory(run)
add_subdirectory(sweep)
add_subdirectory(analysis)
if(PENDULAR_WITH_LAMMPS)
  add_subdirectory(lammps)
endif()

# 0.x: every minor version may change the binary interface. "$ORIGIN": an installed library
# finds the others beside it.
set_target_properties(pendular pendularIO pendularAnalysis pendularSweep PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  INSTALL_RPATH "$ORIGIN")

install(TARGETS pendular pendularIO EXPORT pendularTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${PENDULAR_INSTALL_INCLUDEDIR})
install(TARGETS pendularAnalysis pendularSweep LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The public headers of pendular and pendularIO, in the layout of this folder. The H5*.hpp
# helpers and VtkErrorScope.hpp include HDF5's and VTK's headers, which pendularIO keeps
# private, and are used only inside it; analysis/, sweep/ and lammps/ belong to libraries not
# exported.
install(DIRECTORY ./ DESTINATION ${PENDULAR_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp"
        PATTERN "H5*.hpp" EXCLUDE PATTERN "VtkErrorScope.hpp" EXCLUDE
        PATTERN "analysis" EXCLUDE PATTERN "sweep" EXCLUDE PATTERN "lammps" EXCLUDE)
install(FILES ${PROJECT_BINARY_DIR}/include/core/Version.hpp
        DESTINATION ${PENDULAR_INSTALL_INCLUDEDIR}/core)
