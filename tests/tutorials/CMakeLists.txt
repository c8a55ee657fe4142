# Coarse versions of the tutorials, against their semi-analytic solutions,
# with tolerances that fit those meshes (see each tutorial's README and its refinement table).
set(run ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial)
add_test(NAME tutorials.channel.viscous COMMAND ${run} channel viscous -cells 40 -tol-u 2e-3 -tol-tau 1e-6)
add_test(NAME tutorials.channel.inertial COMMAND ${run} channel inertial -cells 40 -tol-u 2e-3 -tol-tau 1e-6)
add_test(NAME tutorials.channel.plug COMMAND ${run} channel plug -cells 80 -tol-u 3e-2 -tol-tau 1e-4)
# the plug with OpenFOAM's usual U relaxation: converged (the 5000-iteration
# figures of the 0.99999 runs) in 400 iterations through plugRelaxation;
# without it the plug hardly moves (velocity error 0.999 at 80 cells)
add_test(NAME tutorials.channel.plugUsualRelaxation COMMAND ${run} channel plug -cells 80 -relax 0.9 -iterations 400 -tol-u 2e-2 -tol-tau 1e-4)
add_test(NAME tutorials.channel.plugUsualRelaxationFine COMMAND ${run} channel plug -cells 160 -relax 0.7 -iterations 400 -tol-u 6e-3 -tol-tau 1e-4)
# the option in a 3D mesh (the square duct, 20 x 20 cells, a parallel flow:
# nuRelaxMax 1e-6) and in 2D with an inlet and an outlet at its default,
# auto (the pitzDaily step: about 450 iterations; with nuRelaxMax 1e-6 it
# oscillates at the outlet and this test fails)
add_test(NAME tutorials.channel.plugConvergenceDuct COMMAND ${run} channel/plugConvergence -case duct -cells 20 -numax 1 -relax 0.9 -iterations 400 -nuRelaxMax 1e-6 -expect-converged)
add_test(NAME tutorials.channel.plugConvergenceStep COMMAND ${run} channel/plugConvergence -case step -numax 1 -relax 0.9 -iterations 700 -expect-converged)
add_test(NAME tutorials.channel.plugUsualRelaxationParallel COMMAND ${run} channel plug -cells 80 -relax 0.9 -iterations 400 -parallel -tol-u 2e-2 -tol-tau 1e-4)
add_test(NAME tutorials.channel.parallel COMMAND ${run} channel inertial -cells 40 -parallel -tol-u 2e-3 -tol-tau 1e-6)
# pipe (axisymmetric wedge): the profile and the flow rate against the
# semi-analytic pump curve (40 cells; tolerances from tutorials/pipe's mesh
# table), and decomposed on 2 ranks (split along r)
add_test(NAME tutorials.pipe.phi50 COMMAND ${run} pipe phi50 -G 1 -cells 40 -iterations 5000 -tol-u 5e-4 -tol-q 5e-4)
add_test(NAME tutorials.pipe.phi60 COMMAND ${run} pipe phi60 -G 80 -cells 40 -iterations 20000 -tol-u 1e-2 -tol-q 6e-3)
add_test(NAME tutorials.pipe.parallel COMMAND ${run} pipe phi60 -G 80 -cells 40 -iterations 20000 -parallel -tol-u 1e-2 -tol-q 6e-3)
# slump flow (interFoam, the suspension one VOF phase, axisymmetric): the
# spread variant on the coarse mesh (6 cells across the layer) for 60 s, its
# front radius against Roussel & Coussot's (-4.7% there, see
# tutorials/slumpFlow's mesh table), and the suspension's volume kept
add_test(NAME tutorials.slumpFlow.spread COMMAND ${run} slumpFlow spread -refine 0.5 -endTime 60 -tol 6e-2 -tol-volume 1e-4)
# slump variant (t = 0.118) on the coarse mesh (4 mm) for 6 s at its 1 ms
# steps: its slump against Pashias' (von Mises; -3.9% there, -1.8% on the
# default mesh, see tutorials/slumpFlow's tables), the column at rest over its
# last second (0.4% there; at 50 ms steps it is still collapsing)
add_test(NAME tutorials.slumpFlow.slump COMMAND ${run} slumpFlow slump -refine 0.5 -tol 5e-2 -tol-rest 1e-2 -tol-volume 1e-4)
# the same at 50 ms steps with 30 outer correctors: the slump within 1% of
# the 0.25 ms run's (the small-step limit, measured/slumpSteps.csv); with one
# corrector it is 1.9% short at 1 ms and still sinking at 50 ms (run)
add_test(NAME tutorials.slumpFlow.slumpLongSteps
         COMMAND sh -c "ref=$(awk -F, '$1 == 0.5 && $2 == 0.00025 && $3 == 1 { print $9 }' $1) && exec $0 slumpFlow slump -refine 0.5 -maxDeltaT 0.05 -outer 30 -tol-rest 1e-2 -tol-volume 1e-4 -reference $ref -tol-reference 1e-2"
                 ${run} ${PROJECT_SOURCE_DIR}/tutorials/slumpFlow/measured/slumpSteps.csv)
# planar Couette: the profile is exact on any mesh; the wall shear stress is
# sigma_xy(phi, U/H) of the law, computed by OpenFOAM's wallShearStress
add_test(NAME tutorials.planarCouette COMMAND ${run} planarCouette -cells 10 -tol-u 1e-10 -tol-tau 1e-5)
# Taylor-Couette: the wall shear stress from OpenFOAM's wallShearStress on the
# curved rotating wall converges only at first order in the viscous variant
# (4% at 40 cells, below 1% from 320 cells, see tutorials/TaylorCouette/README.md), hence 5% here.
add_test(NAME tutorials.TaylorCouette.viscous COMMAND ${run} TaylorCouette viscous -cells 40 -tol-u 3e-3 -tol-tau 5e-2)
add_test(NAME tutorials.TaylorCouette.shearBand COMMAND ${run} TaylorCouette shearBand -cells 80 -tol-u 2e-2 -tol-tau 2e-2)
# The model in Debian's transient solvers, planar Couette viscous and
# quasistatic, run to steady state
add_test(NAME solvers.pimpleFoam COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runOtherSolver pimpleFoam)
add_test(NAME solvers.nonNewtonianIcoFoam COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runOtherSolver nonNewtonianIcoFoam)
# The calibration loop in reduced form: sweep (2 points), fit, coefficient
# file, verify, and the channel case that #includes the file
add_test(NAME tutorials.demShear.calibration COMMAND ${run} demShear -reduced)
# ... and as a new user first runs it: the default quick sweep (12 runs of
# N = 300, about 10 s on 2 cores) with its default verify tolerance (it
# failed at 0.502 against a fixed 0.5)
add_test(NAME tutorials.demShear.calibrationDefault COMMAND ${run} demShear)
# The reproduction study in quick form (N = 400, two phi, one rate, the four
# readings of eq. 1b): runs end to end, and the paper's own control holds
# (without tangential lubrication a lower viscosity, diverging more weakly)
add_test(NAME tutorials.demShear.reproductionQuick COMMAND ${run} demShear/reproduction -quick)
# Shear-induced migration to the steady state of the suspension balance model
# (40 cells, 4000 iterations; tolerances from tutorials/channelMigration's
# mesh table), the solid volume conserved, and decomposed on 2 ranks
add_test(NAME tutorials.channelMigration.phi45 COMMAND ${run} channelMigration phi45 -cells 40 -iterations 4000 -tol-phi 5e-3 -tol-u 5e-3 -tol-mass 1e-12)
add_test(NAME tutorials.channelMigration.phi55 COMMAND ${run} channelMigration phi55 -cells 40 -iterations 4000 -tol-phi 5e-3 -tol-u 1e-2 -tol-mass 1e-12)
add_test(NAME tutorials.channelMigration.parallel COMMAND ${run} channelMigration phi55 -cells 40 -iterations 4000 -parallel -tol-phi 5e-3 -tol-u 1e-2 -tol-mass 1e-12)
# The same with Debian's pimpleFoam in physical time (2 s steps, 20 pressure
# correctors: with 2 the wall-normal velocity grows from round-off and phi
# leaves [0, 1) within 1000 s; measured 2.1e-3 and 5.1e-3)
add_test(NAME tutorials.channelMigration.pimpleFoam COMMAND ${run} channelMigration phi55 -solver pimpleFoam -cells 40 -iterations 4000 -tol-phi 5e-3 -tol-u 1e-2 -tol-mass 1e-12)
# and on 80 cells at 2 s steps, where the plug's cells cross phiC: the step
# ends where the law's P reaches the Newton model's (without that limit phi
# leaves [0, 1) at 926 s; measured 1.2e-3 and 4.6e-3, 6 calls unconverged)
add_test(NAME tutorials.channelMigration.pimpleFoamPlug COMMAND ${run} channelMigration phi55 -solver pimpleFoam -cells 80 -dt 2 -iterations 4000 -tol-phi 3e-3 -tol-u 1e-2 -tol-mass 1e-12 -max-unconverged 20)
# The migration's Newton iterations on a fine mesh, where P(phi) has kinks
# near phiC (the cap, the yield stress, PQS ~ x^(2/3)): 160 cells, the first
# 1500 iterations (as the centre packs), at most 20 calls unconverged (7
# measured; a forward secant alone for dP/dphi gave 596)
add_test(NAME tutorials.channelMigration.newtonFineMesh COMMAND ${run} channelMigration phi45 -cells 160 -iterations 1500 -max-unconverged 20 -tol-mass 1e-12)
# Migration in wide-gap Taylor-Couette, against the radial balance of the
# particle stress (40 cells, 6000 iterations; tolerances from
# tutorials/TaylorCouetteMigration's mesh table): lambda2 0.8 and 0.5 (the
# steady state depends on it), and decomposed on 2 ranks (the solid volume
# then walks by ~3e-12 a step with the linear solves)
add_test(NAME tutorials.TaylorCouetteMigration.phi55 COMMAND ${run} TaylorCouetteMigration phi55 -cells 40 -iterations 6000 -tol-phi 3e-3 -tol-u 5e-3 -tol-mass 1e-10)
add_test(NAME tutorials.TaylorCouetteMigration.lambda2 COMMAND ${run} TaylorCouetteMigration phi55 -lambda2 0.5 -cells 40 -iterations 6000 -tol-phi 3e-3 -tol-u 6e-3 -tol-mass 1e-10)
# and with Debian's pimpleFoam (100 s steps, 20 pressure correctors; measured
# 1.2e-3 and 2.4e-3)
add_test(NAME tutorials.TaylorCouetteMigration.pimpleFoam COMMAND ${run} TaylorCouetteMigration phi55 -solver pimpleFoam -cells 40 -iterations 6000 -tol-phi 3e-3 -tol-u 5e-3 -tol-mass 1e-10)
add_test(NAME tutorials.TaylorCouetteMigration.parallel COMMAND ${run} TaylorCouetteMigration phi55 -cells 40 -iterations 6000 -parallel -tol-phi 3e-3 -tol-u 5e-3 -tol-mass 2e-9)
# with the normal stress ratios demShear fit gives on the regime map
# (lambda2(phi), lambda3(phi), #include'd in NessSunCoeffs) against the
# semi-analytic profile that integrates their radial balance (measured
# 1.0e-3 and 2.1e-3; the constant 0.8 moves the inner wall's phi from 0.389
# to 0.382)
add_test(NAME tutorials.TaylorCouetteMigration.calibrated COMMAND ${run} TaylorCouetteMigration phi55 -lambdas calibrated -cells 40 -iterations 6000 -tol-phi 3e-3 -tol-u 5e-3 -tol-mass 1e-10)

# Migration in the pipe, against the semi-analytic steady state with its
# plug at phiC (40 cells, 3000 iterations of 2 s: measured phi 1.9e-3, U
# 1.1e-3 at mean 0.45; tutorials/pipeMigration's table)
add_test(NAME tutorials.pipeMigration.phi45 COMMAND ${run} pipeMigration phi45 -cells 40 -iterations 3000 -tol-phi 3e-3 -tol-u 3e-3 -tol-mass 1e-10)
# The pump curve's point with the developed layer: the pipe holds the area
# mean that delivers phi 0.45 at 10 Pa/m (0.41325), and OpenFOAM's flow rate
# and delivered phi are the curve's (measured 3.3e-5 and 2.4e-5)
add_test(NAME tutorials.pipeMigration.delivered45 COMMAND ${run} pipeMigration delivered45 -cells 40 -iterations 3000 -tol-phi 3e-3 -tol-u 3e-3 -tol-q 1e-3 -tol-delivered 5e-4 -tol-mass 1e-10)

# The law fitted to a rheometer's flow curves (Boyer et al.'s law evaluated),
# verified within the form's 17.5%
add_test(NAME tutorials.rheometerFit COMMAND ${run} rheometerFit)

# A developing channel with an inlet and an outlet, coarse (50 x 10 cells,
# 800 iterations, particles of 0.8 mm so that it develops well inside): the
# solid balance of every call within 1e-9 of its throughput, and the
# outlet against the developed state at the same flow rate and delivered phi
# (measured 3.8e-2 and 1.4e-2 on this mesh; 1.2e-2 and 4.3e-3 at 100 x 20,
# d 0.4 mm, tutorials/channelDevelopment's table)
add_test(NAME tutorials.channelDevelopment.coarse COMMAND ${run} channelDevelopment -d 8e-4 -cells 50 10 -iterations 800 -tol-phi 0.06 -tol-u 0.025 -tol-balance 1e-9)

# The decomposed runs take two cores each: ctest -j2 runs them alone, not
# beside another (two mpirun jobs on two cores poll each other to a crawl)
set_tests_properties(tutorials.channel.parallel tutorials.channel.plugUsualRelaxationParallel tutorials.channelMigration.parallel tutorials.pipe.parallel
                     tutorials.TaylorCouetteMigration.parallel PROPERTIES PROCESSORS 2)

# A tutorial option without a value, or with one that is not allowed, stops
# the script before anything runs, naming the option, the value and what is
# allowed (tools/TutorialFunctions optionValue). Before, -cells without a
# value exited 1 without a word, -cells abc and -lambda2 1.5 left the reason
# in run/*/log.*, and slumpFlow -refine 0 meshed a nan domain.
set(expectError ${PROJECT_SOURCE_DIR}/tests/demShear/expectError)
function(bad_option name pattern)
  add_test(NAME tutorials.badOption.${name} COMMAND ${expectError} "${pattern}" ${run} ${ARGN})
endfunction()
bad_option(cellsWithoutValue "-cells needs a value: a whole number >= 1" channel -cells)
bad_option(cellsNotANumber "-cells abc: allowed a whole number >= 1" channelMigration -cells abc)
bad_option(lambda2AboveTwo "-lambda2 2.5: allowed a number in \\(0, 2\\]" TaylorCouetteMigration -lambda2 2.5)
bad_option(lambdasUnknown "-lambdas measured: allowed constant or calibrated" TaylorCouetteMigration -lambdas measured)
bad_option(lambda2WithCalibrated "-lambda2 and -lambdas calibrated: .*give one of them" TaylorCouetteMigration -lambdas calibrated -lambda2 0.8)
bad_option(refineZero "-refine 0: allowed a number > 0" slumpFlow -refine 0)
bad_option(verifyToleranceWord "-tol fast: allowed a number > 0 or auto" demShear -tol fast)

labelQuickTests()
