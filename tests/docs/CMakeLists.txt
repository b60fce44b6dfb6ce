# docs/architecture.md against the code: the files each change touches (counted by the names of
# today's example of each kind), the registry lines and the order of the layers.
add_test(NAME docs.architecture
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkArchitecture.sh ${PROJECT_SOURCE_DIR})
