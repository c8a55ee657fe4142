# Coarse versions of the tutorials, against their semi-analytic solutions,
# with tolerances that fit those meshes (see the README's refinement table).
set(run ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial)
add_test(NAME tutorials.channel.viscous COMMAND ${run} channel viscous -cells 40 -tol-u 2e-3 -tol-tau 1e-6)
add_test(NAME tutorials.channel.inertial COMMAND ${run} channel inertial -cells 40 -tol-u 2e-3 -tol-tau 1e-6)
add_test(NAME tutorials.channel.plug COMMAND ${run} channel plug -cells 80 -tol-u 3e-2 -tol-tau 1e-4)
add_test(NAME tutorials.channel.parallel COMMAND ${run} channel inertial -cells 40 -parallel -tol-u 2e-3 -tol-tau 1e-6)
# planar Couette: the profile is exact on any mesh; the wall shear stress is
# sigma_xy(phi, U/H) of the law, computed by OpenFOAM's wallShearStress
add_test(NAME tutorials.planarCouette COMMAND ${run} planarCouette -cells 10 -tol-u 1e-10 -tol-tau 1e-5)
