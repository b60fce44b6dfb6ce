# Every tutorial's Allrun, run by ctest in a reduced form (label "tutorial").
set(run ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/bin)
set(tiny --set particles.boxLength=5 --set run.endStrain=0.05 --set run.averageFromStrain=0.02)
set(shearOut "postProcessing/summary.json postProcessing/series.csv postProcessing/series.h5 postProcessing/timeSeries.csv postProcessing/plots/*.png")

function(pendular_tutorial_test name)
  add_test(NAME tutorial.${name} COMMAND ${ARGN})
  set_tests_properties(tutorial.${name} PROPERTIES LABELS tutorial TIMEOUT 600)
endfunction()

pendular_tutorial_test(binaryCollision.headOn ${run} binaryCollision/headOn
  "postProcessing/summary.json postProcessing/series.csv postProcessing/series.h5")
pendular_tutorial_test(binaryCollision.modelsB2vsC ${run} binaryCollision/modelsB2vsC
  "postProcessing/bridgeVolume.png postProcessing/bridgeVolume.csv runs/B2/postProcessing/summary.json")
pendular_tutorial_test(shearFlowLiquid.dry ${run} shearFlowLiquid/dry "${shearOut}" ${tiny})
pendular_tutorial_test(shearFlowLiquid.modelC ${run} shearFlowLiquid/modelC "${shearOut}" ${tiny})
pendular_tutorial_test(shearFlowLiquid.denseModelC ${run} shearFlowLiquid/denseModelC
  "${shearOut} VTK/particles.pvd VTK/particles_0.vtp VTK/bridges.pvd checkpoint/state.h5" ${tiny})
pendular_tutorial_test(shearFlowLiquid.sweepPhi
  env SWEEP_DICT=${CMAKE_CURRENT_SOURCE_DIR}/sweeps/sweepPhiLiquid.sweepDict JOBS=2
  ${run} shearFlowLiquid/sweepPhi
  "postProcessing/sweep*.csv postProcessing/sweep-qcond.png postProcessing/sweep-qconv.png")
pendular_tutorial_test(shearFlowHeat.conduction ${run} shearFlowHeat/conduction "${shearOut}" ${tiny})
pendular_tutorial_test(shearFlowHeat.sweepPhi
  env SWEEP_DICT=${CMAKE_CURRENT_SOURCE_DIR}/sweeps/sweepPhiHeat.sweepDict JOBS=2
  ${run} shearFlowHeat/sweepPhi
  "postProcessing/sweep*.csv postProcessing/sweep-qcond.png postProcessing/sweep-qconv.png")
pendular_tutorial_test(staticBed.chainModelA ${run} staticBed/chainModelA
  "postProcessing/summary.json postProcessing/series.h5 postProcessing/timeSeries.csv postProcessing/plots/*.png"
  --set run.endTransferTimes=20)
pendular_tutorial_test(staticBed.chainModelC ${run} staticBed/chainModelC
  "postProcessing/summary.json postProcessing/series.h5 postProcessing/timeSeries.csv postProcessing/plots/*.png"
  --set run.endTransferTimes=20)
pendular_tutorial_test(staticBed.denseModelAC env "TABLE4_RATIOS=6.25 0.625" ${run} staticBed/denseModelAC
  "postProcessing/table4.csv postProcessing/table4.png"
  --set particles.boxLength=5 --set run.endTransferTimes=2)

# How the Allrun scripts find the binaries: etc/bashrc, PATH, PENDULAR_BIN, and the message when
# they cannot (etc/pendularFunctions).
add_test(NAME tutorial.findBinaries
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/findBinaries.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR})
set_tests_properties(tutorial.findBinaries PROPERTIES LABELS tutorial TIMEOUT 300
                     SKIP_RETURN_CODE 77)

# The regime-map tutorials on tiny grids (SWEEP_DICT: tests/tutorials/sweeps/<name>.sweepDict).
foreach(name thinFilmC models filmThickness heat table4)
  pendular_tutorial_test(regimeMap.${name}
    env SWEEP_DICT=${CMAKE_CURRENT_SOURCE_DIR}/sweeps/${name}.sweepDict JOBS=2
    ${run} regimeMap/${name} "postProcessing/sweep*.csv postProcessing/sweep*.h5")
endforeach()
pendular_tutorial_test(regimeMap.table3 ${run} regimeMap/table3
  "postProcessing/sweep*.csv postProcessing/sweep*.h5")
