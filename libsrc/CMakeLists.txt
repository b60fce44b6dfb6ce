# The two libraries: pendular (physics, Eigen only) and pendularIO (case files, VTK, HDF5, JSON).
# Each concern folder adds its own explicit source list with target_sources. Inside this tree
# and in projects that find_package(pendular) they are pendular::pendular, pendular::pendularIO.
add_library(pendular SHARED)
add_library(pendular::pendular ALIAS pendular)
target_include_directories(pendular PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${PENDULAR_INSTALL_INCLUDEDIR}>)
target_compile_features(pendular PUBLIC cxx_std_20)
target_link_libraries(pendular PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX
                      PRIVATE pendular_warnings pendular_optimise pendular_native)

add_library(pendularIO SHARED)
add_library(pendular::pendularIO ALIAS pendularIO)
target_link_libraries(pendularIO PUBLIC pendular Boost::program_options nlohmann_json::nlohmann_json
                      PRIVATE pendular_warnings pendular_optimise pendular_native)

# 0.x: every minor version may change the binary interface. "$ORIGIN": pendularIO finds the
# installed pendular beside it.
set_target_properties(pendular pendularIO PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  INSTALL_RPATH "$ORIGIN")

add_subdirectory(core)
add_subdirectory(neighbour)
add_subdirectory(contact)
add_subdirectory(transfer)
add_subdirectory(boundary)
add_subdirectory(setup)
add_subdirectory(measure)
add_subdirectory(solver)
add_subdirectory(io)
add_subdirectory(run)

install(TARGETS pendular pendularIO EXPORT pendularTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${PENDULAR_INSTALL_INCLUDEDIR})
# The public headers, in the layout of this folder. The H5*.hpp helpers and VtkErrorScope.hpp
# include HDF5's and VTK's headers, which pendularIO keeps private, and are used only inside it.
install(DIRECTORY ./ DESTINATION ${PENDULAR_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp"
        PATTERN "H5*.hpp" EXCLUDE PATTERN "VtkErrorScope.hpp" EXCLUDE)
install(FILES ${PROJECT_BINARY_DIR}/include/core/Version.hpp
        DESTINATION ${PENDULAR_INSTALL_INCLUDEDIR}/core)
