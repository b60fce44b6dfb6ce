# Every tutorial's Allrun, run by ctest in a reduced form (label "tutorial").
set(run ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/bin)
set(tiny --set particles.boxLength=5 --set run.endStrain=0.05 --set run.averageFromStrain=0.02)
set(shearOut "postProcessing/summary.json postProcessing/series.csv postProcessing/series.h5 postProcessing/timeSeries.csv postProcessing/plots/*.png")

# TUTORIAL_CHECKS (runTutorial.sh): the physics figure of each tutorial that its README states.
set(summary postProcessing/summary.json)
set(roundOff 1e-12)

function(pendular_tutorial_test name)
  add_test(NAME tutorial.${name} COMMAND ${ARGN})
  set_tests_properties(tutorial.${name} PROPERTIES LABELS tutorial TIMEOUT 600)
endfunction()

pendular_tutorial_test(binaryCollision.headOn
  env "TUTORIAL_CHECKS=json ${summary} restitutionMeasured 0.9 0.01" ${run} binaryCollision/headOn
  "postProcessing/summary.json postProcessing/series.csv postProcessing/series.h5")
pendular_tutorial_test(binaryCollision.modelsB2vsC
  env "TUTORIAL_CHECKS=csv postProcessing/bridgeVolume.csv max bridgeVolumeStar 0.134 0.002"
  ${run} binaryCollision/modelsB2vsC
  "postProcessing/bridgeVolume.png postProcessing/bridgeVolume.csv runs/B2/postProcessing/summary.json")
pendular_tutorial_test(binaryCollision.hertz
  env JOBS=2 "TUTORIAL_CHECKS=csvBelow postProcessing/hertz.csv max restitutionError 0.01|csvBelow postProcessing/hertz.csv max contactTimeError 0.01"
  ${run} binaryCollision/hertz
  "postProcessing/hertz.csv postProcessing/contactTime.png postProcessing/sweep.csv")
pendular_tutorial_test(binaryCollision.viscousCapture
  env JOBS=2 "TUTORIAL_CHECKS=csvBelow postProcessing/viscousCapture.csv restitution=0.5 relativeDifference 0.1|csvBelow postProcessing/viscousCapture.csv restitution=0.9 relativeDifference 0.1"
  ${run} binaryCollision/viscousCapture
  "postProcessing/viscousCapture.csv postProcessing/stokes.csv postProcessing/effectiveRestitution.png")
pendular_tutorial_test(shearFlowLiquid.dry env "TUTORIAL_CHECKS=json ${summary} N 119 0"
  ${run} shearFlowLiquid/dry "${shearOut}" ${tiny})
set(liquidConserved "TUTORIAL_CHECKS=jsonBelow ${summary} liquidBalanceRelError ${roundOff}")
pendular_tutorial_test(shearFlowLiquid.modelC env "${liquidConserved}"
  ${run} shearFlowLiquid/modelC "${shearOut}" ${tiny})
pendular_tutorial_test(shearFlowLiquid.denseModelC env "${liquidConserved}"
  ${run} shearFlowLiquid/denseModelC
  "${shearOut} VTK/particles.pvd VTK/particles_0.vtp VTK/bridges.pvd checkpoint/state.h5" ${tiny})
# The box of 9 d_p holds the largest lognormal sphere (4 d_max/d_p = 8.2). The class number
# fractions of the averaging region within 4 binomial errors of the distribution's (both beds).
pendular_tutorial_test(shearFlowLiquid.polydisperse
  env "${liquidConserved}|jsonBelow runs/bidisperse/${summary} liquidBalanceRelError ${roundOff}|csvBelow postProcessing/sizeClasses.csv max numberFractionZ 4"
  ${run} shearFlowLiquid/polydisperse
  "${summary} postProcessing/sizeClasses.csv postProcessing/pairings.csv postProcessing/sizeClasses-film.png postProcessing/sizeClasses-liquid.png postProcessing/sizeClasses-Zc.png postProcessing/sizeClasses-Zb.png postProcessing/pairings-qcond.png runs/bidisperse/${summary}"
  --set particles.boxLength=9 --set run.endStrain=0.05 --set run.averageFromStrain=0.02)
pendular_tutorial_test(shearFlowLiquid.sweepPhi
  env SWEEP_DICT=${CMAKE_CURRENT_SOURCE_DIR}/sweeps/sweepPhiLiquid.sweepDict JOBS=2
  "TUTORIAL_CHECKS=csvBelow postProcessing/sweep.sweepPhiLiquid.sweepDict.csv max liquidBalanceRelError ${roundOff}"
  ${run} shearFlowLiquid/sweepPhi
  "postProcessing/sweep*.csv postProcessing/sweep-qcond.png postProcessing/sweep-qconv.png")
# Every point conserves liquid with the capillary force on, and the strongest cohesion holds
# more contacts than the weakest at both volume fractions and for both models (trends.csv).
pendular_tutorial_test(shearFlowLiquid.cohesiveC
  env SWEEP_DICT=${CMAKE_CURRENT_SOURCE_DIR}/sweeps/cohesiveC.sweepDict JOBS=2
  "TUTORIAL_CHECKS=csvBelow postProcessing/cohesion.csv max liquidBalanceRelError ${roundOff}|csvBelow postProcessing/trends.csv max ZcLowOverHigh 0.9|csv postProcessing/sweep.cohesiveC.sweepDict.csv max bridgeForces.cohesionOverInertia 314.159 1e-5"
  ${run} shearFlowLiquid/cohesiveC
  "postProcessing/sweep*.csv postProcessing/cohesion.csv postProcessing/trends.csv postProcessing/cohesion-*.png")
pendular_tutorial_test(shearFlowHeat.conduction
  env "TUTORIAL_CHECKS=jsonBelow ${summary} heatBalanceRelError ${roundOff}"
  ${run} shearFlowHeat/conduction "${shearOut}" ${tiny})
pendular_tutorial_test(shearFlowHeat.sweepPhi
  env SWEEP_DICT=${CMAKE_CURRENT_SOURCE_DIR}/sweeps/sweepPhiHeat.sweepDict JOBS=2
  "TUTORIAL_CHECKS=csvBelow postProcessing/sweep.sweepPhiHeat.sweepDict.csv max heatBalanceRelError ${roundOff}"
  ${run} shearFlowHeat/sweepPhi
  "postProcessing/sweep*.csv postProcessing/sweep-qcond.png postProcessing/sweep-qconv.png")
pendular_tutorial_test(staticBed.chainModelA
  env "TUTORIAL_CHECKS=json ${summary} qcondStar 0.95 0.002" ${run} staticBed/chainModelA
  "postProcessing/summary.json postProcessing/series.h5 postProcessing/timeSeries.csv postProcessing/plots/*.png"
  --set run.endTransferTimes=20)
pendular_tutorial_test(staticBed.chainModelC
  env "TUTORIAL_CHECKS=json ${summary} qcondStar 0.0636 0.002" ${run} staticBed/chainModelC
  "postProcessing/summary.json postProcessing/series.h5 postProcessing/timeSeries.csv postProcessing/plots/*.png"
  --set run.endTransferTimes=20)
# The README's box (8 d_p) at the cheapest ratio.
pendular_tutorial_test(staticBed.denseModelAC
  env TABLE4_RATIOS=0.625 "TUTORIAL_CHECKS=csv postProcessing/table4.csv model=C qcondStar 0.076 0.01"
  ${run} staticBed/denseModelAC "postProcessing/table4.csv postProcessing/table4.png")

# The LAMMPS tutorial, only where pendular-lammps is built (as tests/lammps): the study's box
# (3223 and 4125 spheres) for 63 steps of each code from the same state; the averages need the
# long run (docs/lammps.md), what a short one checks is the liquid balance of every run, no
# negative film or bridge in LAMMPS, and that the table and the series are written.
if(PENDULAR_WITH_LAMMPS)
  pendular_tutorial_test(lammps.shearBox
    env "TUTORIAL_CHECKS=csvBelow postProcessing/crossCheck.csv max liquidBalanceRelError ${roundOff}|csvBelow postProcessing/crossCheck.csv max negativeSamples 0"
    ${run} lammps/shearBox
    "postProcessing/crossCheck.csv runs/lammps-*/series.txt runs/pendular-*/postProcessing/summary.json log.crossCheck"
    --endStrain 0.02 --averageFromStrain 0.01)
else()
  add_test(NAME tutorial.lammps.shearBox.skipped COMMAND sh -c "echo 'pendular-lammps is not built (PENDULAR_LAMMPS off or LAMMPS not found)'; exit 77")
  set_tests_properties(tutorial.lammps.shearBox.skipped PROPERTIES SKIP_RETURN_CODE 77 LABELS tutorial)
endif()

# How the Allrun scripts find the binaries: etc/bashrc, PATH, PENDULAR_BIN, and the message when
# they cannot (etc/pendularFunctions).
add_test(NAME tutorial.findBinaries
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/findBinaries.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR})
set_tests_properties(tutorial.findBinaries PROPERTIES LABELS tutorial TIMEOUT 300
                     SKIP_RETURN_CODE 77)

# The regime-map tutorials on tiny grids (SWEEP_DICT: tests/tutorials/sweeps/<name>.sweepDict).
# Their READMEs' figures need the full grids; what a tiny grid can check is the balance of every
# point, which their READMEs state as well.
foreach(name thinFilmC models filmThickness heat table4)
  set(column liquidBalanceRelError)
  if(name STREQUAL heat)
    set(column heatBalanceRelError)
  endif()
  pendular_tutorial_test(regimeMap.${name}
    env SWEEP_DICT=${CMAKE_CURRENT_SOURCE_DIR}/sweeps/${name}.sweepDict JOBS=2
    "TUTORIAL_CHECKS=csvBelow postProcessing/sweep.${name}.sweepDict.csv max ${column} ${roundOff}"
    ${run} regimeMap/${name} "postProcessing/sweep*.csv postProcessing/sweep*.h5")
endforeach()
# The preset's arm of thinFilmC (a table with a liquid.rules column, fitted and plotted as its
# own arm by the Allrun): every point conserves liquid.
pendular_tutorial_test(regimeMap.thinFilmC.study2014
  env SWEEP_DICT=${CMAKE_CURRENT_SOURCE_DIR}/sweeps/thinFilmCStudy2014.sweepDict JOBS=2
  "TUTORIAL_CHECKS=csvBelow postProcessing/sweep.thinFilmCStudy2014.sweepDict.csv max liquidBalanceRelError ${roundOff}"
  ${run} regimeMap/thinFilmC "postProcessing/sweep*.csv postProcessing/qcond-gammaStar-study2014-Gamma1e-3.png")
pendular_tutorial_test(regimeMap.table3
  env "TUTORIAL_CHECKS=csv postProcessing/sweep.csv point=A_lian_referenceTimeOverContactTime6.25e-3 movedToSphere1Star 0.5 0.001|csv postProcessing/sweep.csv point=B2_lian_referenceTimeOverContactTime6.25e-3 movedToSphere1Star 0.0335 0.002"
  ${run} regimeMap/table3
  "postProcessing/sweep*.csv postProcessing/sweep*.h5")

# The LAMMPS tutorials (pendular-lammps), when it is built: a drum of about 200 spheres turned for
# a tenth of a revolution on 2 ranks per model; its README states the balance at round-off.
if(PENDULAR_WITH_LAMMPS)
  pendular_tutorial_test(lammps.rotatingDrum
    env RD=7 LD=4 SETTLE=0.05 REVOLUTIONS=0.1 NP=2
    "TUTORIAL_CHECKS=csvBelow postProcessing/mixing.csv max balanceRelError ${roundOff}"
    ${run} lammps/rotatingDrum
    "postProcessing/mixing.csv postProcessing/mixing.png postProcessing/drum_C.*.png VTK/C/particles.pvd VTK/C/bridges.pvd VTK/A/particles.pvd")
  set_tests_properties(tutorial.lammps.rotatingDrum PROPERTIES PROCESSORS 2)
  # The hopper of about 230 spheres (a cone of 12 d), discharged for 0.1 s per model on 2 ranks:
  # spheres leave through the orifice and the box, and the liquid balances to round-off; the
  # pour region (a wetRegion) gave each of the 80 wet spheres L_p,0 = (pi/2) 1e-3 (2 mm)^3 and
  # no more (model A: equal films exchange nothing), 80 L_p,0 = 1.0053096e-9 m^3.
  pendular_tutorial_test(lammps.hopper
    env HD=12 DRY=150 WET=80 SETTLE=0.12 DISCHARGE=0.1 NP=2
    "TUTORIAL_CHECKS=csvBelow postProcessing/discharge.csv max balanceRelError ${roundOff}|csv postProcessing/discharge.csv model=A injected 1.0053096e-9 1e-5"
    ${run} lammps/hopper
    "postProcessing/discharge.csv postProcessing/stream.csv postProcessing/rate.csv postProcessing/discharge.png postProcessing/stream.png postProcessing/hopper_C.*.png VTK/C/particles.pvd VTK/C/bridges.pvd VTK/A/particles.pvd")
  set_tests_properties(tutorial.lammps.hopper PROPERTIES PROCESSORS 2)
endif()

# The README's ./Allrun then ./Alltest on a tree laid out as a clone (its build/ a link to this
# one): the tests that copy tutorials see none of the outputs ./Allrun leaves; ./Allrun twice;
# ./Allclean (readmeOrder.sh says what it proves). Serial: it mounts a tmpfs (fullDisk.sh, as
# root) and runs ./Allwmake on this build, which must find everything built.
add_test(NAME tutorial.readmeOrder
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/readmeOrder.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(tutorial.readmeOrder PROPERTIES LABELS tutorial TIMEOUT 300 RUN_SERIAL TRUE
                     SKIP_RETURN_CODE 77)
