# The installation: cmake --install into a temporary prefix, then a project outside pendular
# uses it through find_package(pendular) (installAndUse.sh).
add_test(NAME install.findPackage
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/installAndUse.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR})
set_tests_properties(install.findPackage PROPERTIES LABELS install TIMEOUT 300)

# Allwmake's advice when python3-paraview blocks libvtk9-dev (Debian 12), with faked packages.
add_test(NAME install.paraviewConflict
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paraviewConflict.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(install.paraviewConflict PROPERTIES LABELS install TIMEOUT 60)
