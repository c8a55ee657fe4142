# The plugRelaxation fvOption's bad inputs: each stops the run at start-up
# with a message naming the keyword or the setting and what is allowed.
# (Its effect, the plug converging with U relaxed by 0.7-0.9, is checked by
# tests/tutorials: tutorials.channel.plugUsualRelaxation*.)
set(check ${CMAKE_CURRENT_SOURCE_DIR}/checkPlugRelaxation)
function(bad_plug_relaxation name pattern)
  add_test(NAME openfoam.plugRelaxation.badInput.${name} COMMAND ${check} --expect-fail ${pattern} ${ARGN})
endfunction()
bad_plug_relaxation(simpleNotSimplec "needs SIMPLEC: 'consistent' is off" consistent:no)
bad_plug_relaxation(nuRelaxMaxZero "Entry 'nuRelaxMax' .* is not allowed: 0$" nuRelaxMax=0)
bad_plug_relaxation(noViscosityField "there is no viscosity field 'nuX'" nu=nuX)
bad_plug_relaxation(nuRelaxMaxWord "Entry 'nuRelaxMax' .* is not allowed: fast$" nuRelaxMax=fast)
# simpleFoam reads SIMPLE only: a PIMPLE dictionary without SIMPLEC beside it
# (a case for both solvers, as tutorials/channelMigration) is not refused
add_test(NAME openfoam.plugRelaxation.pimpleDictionaryIgnoredBySimpleFoam COMMAND ${check} --expect-pass pimple:no)

labelQuickTests()
