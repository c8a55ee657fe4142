# The suspensionMigration function object's bad inputs: each stops the run
# with a message naming the keyword or the cause and what is allowed
set(check ${CMAKE_CURRENT_SOURCE_DIR}/checkMigration)
function(bad_migration name pattern)
  add_test(NAME openfoam.migration.badInput.${name} COMMAND ${check} --expect-fail ${pattern} ${ARGN})
endfunction()
bad_migration(lambda2AboveTwo "Entry 'lambda2' = 2.5 .*out of range" lambda2=2.5)
# the ratios are the material's: NessSunCoeffs' and the function object's
# must not disagree; the model checks its own
bad_migration(ratiosGivenTwice "The normal stress ratios are given twice: lambda2 0.8, lambda3 0.5 in .*and the material's in NessSunCoeffs \\(lambda2 from constant/transportProperties\\): lambda2 1," coeff:lambda2=1.0 lambda2=0.8)
bad_migration(ratiosGivenTwiceVarying "given twice: .*lambda2 0.8, lambda3 0.5 at phiC, varying with phi" coeff:lambda2SlopeBelow=1 lambda3=0.5)
bad_migration(ratiosNegativeAtLowPhi "lambda3 is -1.84 at phi = 0 .*must stay in \\(0, 2\\]" coeff:lambda3SlopeBelow=4)
bad_migration(lambda3Zero "Entry 'lambda3' = 0 .*out of range" lambda3=0)
bad_migration(negativeExponent "Entry 'hindranceExponent' = -1 .*out of range" hindranceExponent=-1)
bad_migration(unknownHindrance "Unknown hindrance Stokes in" hindrance=Stokes)
bad_migration(linearRelTolAboveRange "Entry 'linearRelTol' = 0.5 .*out of range" linearRelTol=0.5)
bad_migration(unknownKeyword "Unknown keyword 'lambda22' .*Allowed for suspensionMigration" lambda22=0.8)
bad_migration(phiMaxBelowThePhi "phiMax 0.5 .* is not above the solid fraction alpha.particles = 0.55" phi:0.55 phiMax=0.5)
bad_migration(notNessSun "This case has transportModel KriegerDougherty" transport:KriegerDougherty)
# found at start-up, not at the first call: with timeStart beyond the run's
# end the old code ran to the end without a word
bad_migration(earlyNotNessSun "This case has transportModel KriegerDougherty" transport:KriegerDougherty timeStart=100000)
bad_migration(earlyUniformPhi "the NessSun model takes a uniform solid fraction" coeff:phi=0.5 timeStart=100000)
bad_migration(earlyNoScheme "div\\(phi,alpha.particles\\)" noScheme timeStart=100000)
bad_migration(earlyNoSolver "alpha.particles" noSolver timeStart=100000)
bad_migration(secondMigration "which function object migration moves already" second timeStart=100000)


# a steady solver relaxing U without the plugRelaxation fvOption: the plug
# crawls and the steady state depends on the mesh and the factor; said at
# start-up (the tutorials' recipe, U 0.9 with the option, or 0.99999
# without it, says nothing)
set(plugWarning "U equation is relaxed by 0.9 .*no plugRelaxation fvOption is active")
add_test(NAME openfoam.migration.warnsWithoutPlugRelaxation COMMAND ${check} --expect-log ${plugWarning} noPlugRelaxation)
add_test(NAME openfoam.migration.quietWithPlugRelaxation COMMAND ${check} --expect-no-log "no plugRelaxation fvOption")
add_test(NAME openfoam.migration.quietUnrelaxed COMMAND ${check} --expect-no-log "no plugRelaxation fvOption" noPlugRelaxation relaxU:0.99999)

# restarts continue exactly: phi written after each time's call (the last
# call included) and the viscosity following it at once; a run stopped at 200
# and continued ends where the uninterrupted run ends, to the written digits
# (before: 7.6e-5 apart with simpleFoam)
set(restart ${CMAKE_CURRENT_SOURCE_DIR}/checkRestart)
add_test(NAME openfoam.migration.restart COMMAND ${restart})
add_test(NAME openfoam.migration.restartFromTheStart COMMAND ${restart} -time-start 0)
add_test(NAME openfoam.migration.restartPimpleFoam COMMAND ${restart} -solver pimpleFoam)
add_test(NAME openfoam.migration.restartParallel COMMAND ${restart} -parallel)
set_tests_properties(openfoam.migration.restartParallel PROPERTIES PROCESSORS 2)
bad_migration(phiDiluteAbovePhiC "phiDilute 0.6 .* is not below the law's phiC" phiDilute=0.6)


# open boundaries and clear fluid (checkOpenChannel: a developing 2D channel,
# measured by OpenFOAM's own volFieldValue and surfaceFieldValue): every
# call changes the solid volume by dt (in - out), and phi never goes below 0.
# Before: a fixedValue or inletOutlet inlet added half the throughput again
# per call (5.3e-1 of it; mixed 2.5e-1), and a clear layer went to -4e-3.
set(open ${CMAKE_CURRENT_SOURCE_DIR}/checkOpenChannel)
add_test(NAME openfoam.migration.inletFixedValue COMMAND ${open} -inlet fixedValue)
add_test(NAME openfoam.migration.inletOutlet COMMAND ${open} -inlet inletOutlet -outlet inletOutlet)
add_test(NAME openfoam.migration.inletMixed COMMAND ${open} -inlet mixed -solver pimpleFoam -dt 1)
add_test(NAME openfoam.migration.inletZeroGradient COMMAND ${open} -inlet zeroGradient -bounded)
add_test(NAME openfoam.migration.clearWallLayer COMMAND ${open} -clear-wall 0.2 -dt 0.2 -cells 16 24)
add_test(NAME openfoam.migration.clearWallLayerLongSteps COMMAND ${open} -clear-wall 0.2 -dt 20 -U0 2.5e-5)
add_test(NAME openfoam.migration.clearInflow COMMAND ${open} -phi-in 0 -clear-wall 0.1)
add_test(NAME openfoam.migration.fillingClearChannel COMMAND ${open} -phi 0 -phi-in 0.5 -solver pimpleFoam -dt 1)

# The round trip of the normal stress ratios: demShear fit on a table whose
# ratios lie on lines worked by hand (tests/demShear/inputs/ratioLines.csv:
# lambda2 = 1 + 2 (phi - 0.58) below phiC = 0.58, 1 + (phi - 0.58) above;
# lambda3 = 0.9 + 4 (phi - 0.58), 0.9 + 0.5 (phi - 0.58); inertial rows far
# off, which the fit leaves out), its coefficients file #include'd in
# NessSunCoeffs, and the function object taking those lines from there
if(TARGET demShear)
  set(in ${PROJECT_SOURCE_DIR}/tests/demShear/inputs)
  add_test(NAME openfoam.migration.calibratedRatiosRoundTrip
           COMMAND sh -c "d=$(mktemp -d) && $0 fit --table $1 --start $2 --output $d/nessSunCoeffs > $d/fit.txt && $3 --expect-log 'lambda2 1, lambda3 0.9 at phiC, slopes below 2 4, above 1 0.5, held outside phi \\[0.46, 0.66\\] \\(from NessSunCoeffs, constant/nessSunCoeffs\\)' include:$d/nessSunCoeffs; s=$?; rm -rf $d; exit $s"
                   $<TARGET_FILE:demShear> ${in}/ratioLines.csv ${in}/phiC058.coeffs ${check})
endif()

# The migration benchmark (src/suspensionMigration/README.md's cost figures)
# in a tiny form, so that a change elsewhere cannot break it unseen: it runs
# and prints both cases' ratios
add_test(NAME bench.migration.runs
         COMMAND sh -c "out=$($0 8 simpleFoam) && echo \"$out\" && echo \"$out\" | grep -q '^channel1D  simpleFoam.*of the flow solve' && echo \"$out\" | grep -q '^box3D      simpleFoam.*of the flow solve'"
                 ${PROJECT_SOURCE_DIR}/bench/migration)

labelQuickTests()
