# Applications: one folder per solver, each a thin main() over the libraries.
set(pendular_applications binaryCollision shearFlowLiquid shearFlowHeat staticBed)
foreach(app ${pendular_applications})
  add_executable(${app} ${app}/${app}.cpp)
  target_link_libraries(${app} PRIVATE pendular::pendularIO pendular_warnings pendular_optimise)
endforeach()
install(TARGETS ${pendular_applications} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
