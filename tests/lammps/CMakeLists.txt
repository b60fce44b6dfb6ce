# pendular-lammps end to end (lammpsTest.sh): the frozen chain's closed forms (Eqs. 45, 47), a
# wet-dry collision against binaryCollision, conservation of liquid in a sheared bed on 1, 2
# and 3 ranks, rank independence, restart, bad input. Without PENDULAR_LAMMPS (or without
# LAMMPS) one test stands for them and is reported as skipped.
if(NOT PENDULAR_WITH_LAMMPS)
  add_test(NAME lammps.skipped COMMAND sh -c "echo 'pendular-lammps is not built (PENDULAR_LAMMPS off or LAMMPS not found)'; exit 77")
  set_tests_properties(lammps.skipped PROPERTIES SKIP_RETURN_CODE 77 LABELS lammps)
  return()
endif()

set(lammps_test ${CMAKE_CURRENT_SOURCE_DIR}/lammpsTest.sh)
set(lammps_bin ${PROJECT_BINARY_DIR}/bin)
function(pendular_lammps_test name ranks)
  add_test(NAME lammps.${name}.np${ranks} COMMAND ${lammps_test} ${lammps_bin} ${name} ${ranks})
  set_tests_properties(lammps.${name}.np${ranks} PROPERTIES LABELS lammps TIMEOUT 120
                       PROCESSORS ${ranks})
endfunction()

foreach(model A C)
  foreach(n 5 20)
    pendular_lammps_test(chain-${model}-${n} 1)
  endforeach()
  pendular_lammps_test(chain-${model}-5 2)
endforeach()
foreach(ranks 1 2 3)
  pendular_lammps_test(conservation-C ${ranks})
  pendular_lammps_test(conservation-B2 ${ranks})
endforeach()
pendular_lammps_test(ranks-C 2)
pendular_lammps_test(ranks-C 3)
pendular_lammps_test(collision-B2 1)
pendular_lammps_test(collision-C 1)
pendular_lammps_test(bridgeForce-willett 1)
pendular_lammps_test(bridgeForce-willett 2)
pendular_lammps_test(bridgeForce-rabinovich 2)
pendular_lammps_test(restart-C 1)
pendular_lammps_test(restart-C 2)
pendular_lammps_test(badInput 1)
