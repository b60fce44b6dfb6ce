# The libraries: pendular (physics, Eigen only), pendularIO (case files, VTK, HDF5, JSON) and
# pendularAnalysis (fits of post-processed results with Ceres Solver, for the utilities).
# Each concern folder adds its own explicit source list with target_sources.
add_library(pendular SHARED)
target_include_directories(pendular PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/include)
target_link_libraries(pendular PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE pendular_warnings
                      pendular_optimise)
target_compile_options(pendular PUBLIC $<$<CONFIG:Release>:-O3>)

add_library(pendularIO SHARED)
target_include_directories(pendularIO PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pendularIO PUBLIC pendular Boost::program_options nlohmann_json::nlohmann_json
                      PRIVATE pendular_warnings pendular_optimise)

# Ceres is private: the headers of analysis do not expose it, and it never enters pendular.
add_library(pendularAnalysis SHARED)
target_include_directories(pendularAnalysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pendularAnalysis PUBLIC pendularIO PRIVATE Ceres::ceres pendular_warnings
                      pendular_optimise)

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
add_subdirectory(sweep)
add_subdirectory(analysis)
