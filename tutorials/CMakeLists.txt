# The tutorials, installed as case directories to copy, without the outputs of runs made in the
# source tree (the names in etc/caseOutputs, the same list Allclean removes).
file(STRINGS ${PROJECT_SOURCE_DIR}/etc/caseOutputs pendular_case_outputs REGEX "^[^#]")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/etc/caseOutputs)
set(pendular_output_excludes)
foreach(output IN LISTS pendular_case_outputs)
  string(STRIP "${output}" output)
  list(APPEND pendular_output_excludes PATTERN "${output}" EXCLUDE)
endforeach()
install(DIRECTORY ./ DESTINATION ${PENDULAR_INSTALL_DATADIR}/tutorials USE_SOURCE_PERMISSIONS
        PATTERN CMakeLists.txt EXCLUDE ${pendular_output_excludes})
