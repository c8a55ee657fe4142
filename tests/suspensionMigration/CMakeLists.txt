# The suspensionMigration function object's bad inputs: each stops the run
# with a message naming the keyword or the cause and what is allowed
set(check ${CMAKE_CURRENT_SOURCE_DIR}/checkMigration)
function(bad_migration name pattern)
  add_test(NAME openfoam.migration.badInput.${name} COMMAND ${check} --expect-fail ${pattern} ${ARGN})
endfunction()
bad_migration(lambda2AboveOne "Entry 'lambda2' = 1.5 .*out of range" lambda2=1.5)
bad_migration(lambda3Zero "Entry 'lambda3' = 0 .*out of range" lambda3=0)
bad_migration(negativeExponent "Entry 'hindranceExponent' = -1 .*out of range" hindranceExponent=-1)
bad_migration(unknownHindrance "Unknown hindrance Stokes in" hindrance=Stokes)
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
