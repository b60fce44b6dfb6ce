# The installation: cmake --install into a temporary prefix, then a project outside pendular
# uses it through find_package(pendular) (installAndUse.sh).
add_test(NAME install.findPackage
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/installAndUse.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR})
set_tests_properties(install.findPackage PROPERTIES LABELS install TIMEOUT 300)
