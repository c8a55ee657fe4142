# OpenFOAM checks of libsuspensionViscosityModels, run through checkModel
# (needs ./Allwmake: the library and testSuspensionViscosity).
set(check ${CMAKE_CURRENT_SOURCE_DIR}/checkModel)

# nu in every cell equals the plain C++ law, at many (phi, gammaDot) points,
# and re-reading transportProperties picks up new coefficients
foreach(model NessSun NessSunTrulsson KriegerDougherty MaronPierce Eilers MorrisBoulay
              BoyerGuazzelliPouliquen)
  add_test(NAME openfoam.homogeneousShear.${model} COMMAND ${check} ${model} -reread)
endforeach()
add_test(NAME openfoam.homogeneousShear.readsSolidFraction COMMAND ${check} NessSun -readAlpha)
add_test(NAME openfoam.homogeneousShear.parallel COMMAND ${check} --parallel NessSun)
# a uniform solid fraction (phi 0.57;) instead of a field: the law at 0.57
# in every cell although the registered alpha.particles varies
add_test(NAME openfoam.homogeneousShear.uniformPhi
         COMMAND ${check} --entries "d 1e-4, rho 1000, kn 100, nuFluid 1e-4, nuMax 1e30, phi 0.57," NessSun
                 -uniformPhi 0.57)
add_test(NAME openfoam.homogeneousShear.uniformPhiClassic
         COMMAND ${check} --entries "nuFluid 1e-6, nuMax 1e30, phi 0.5," MaronPierce -uniformPhi 0.5)

# The models' own strain rate (computed without cell-sized temporaries) is
# OpenFOAM's strainRate() bit for bit, on meshes with every kind of patch,
# serial and decomposed, and with a gradScheme other than Gauss linear
set(checkRate ${CMAKE_CURRENT_SOURCE_DIR}/checkStrainRate)
foreach(mesh box planar wedge)
  add_test(NAME openfoam.strainRate.${mesh} COMMAND ${checkRate} ${mesh})
endforeach()
add_test(NAME openfoam.strainRate.boxParallel COMMAND ${checkRate} box --parallel)
add_test(NAME openfoam.strainRate.wedgeParallel COMMAND ${checkRate} wedge --parallel)
add_test(NAME openfoam.strainRate.leastSquares COMMAND ${checkRate} box --scheme leastSquares)
add_test(NAME openfoam.strainRate.limitedWedge
         COMMAND ${checkRate} wedge --scheme "cellLimited Gauss linear 1")

# Bad input: each must stop with a message naming the key and what is allowed.
# Entries are separated by commas here (checkModel turns them into ';').
function(bad_input name pattern model entries)
  add_test(NAME openfoam.badInput.${name}
           COMMAND ${check} --expect-fail ${pattern} ${model} ${entries} ${ARGN})
endfunction()
bad_input(missingCoefficient "Missing required entry 'd'" NessSun "rho 1000, kn 100, nuFluid 1e-4,")
bad_input(negativeStiffness "Entry 'kn' = -100 .*out of range" NessSun
          "d 1e-4, rho 1000, kn -100, nuFluid 1e-4,")
bad_input(negativeViscosity "Entry 'nuFluid' = -1e-05 .*out of range" NessSun
          "d 1e-4, rho 1000, kn 100, nuFluid -1e-5,")
bad_input(phiCOutOfRange "Entry 'phiC' = 1.2 .*out of range" NessSun
          "d 1e-4, rho 1000, kn 100, nuFluid 1e-4, phiC 1.2,")
bad_input(negativePrefactor "Entry 'alphaQS' = -0.1 .*out of range" NessSun
          "d 1e-4, rho 1000, kn 100, nuFluid 1e-4, alphaQS -0.1,")
bad_input(unknownStressRatioLaw "Unknown stressRatioLaw muI" NessSun
          "d 1e-4, rho 1000, kn 100, nuFluid 1e-4, stressRatioLaw muI,")
# a word or two numbers where one number belongs (nan was read as a name
# and reported as "attempt to read beyond EOF")
bad_input(phiNotANumber "Entry 'phi' in dictionary .* is not a number: 'nan'" NessSun
          "d 1e-4, rho 1000, kn 100, nuFluid 1e-4, phi nan,")
bad_input(twoNumbers "Entry 'kn' in dictionary .* is not a number: '100 5'" NessSun
          "d 1e-4, rho 1000, kn 100 5, nuFluid 1e-4,")
bad_input(classicNotANumber "Entry 'nuFluid' in dictionary .* is not a number: 'inf'" KriegerDougherty
          "nuFluid inf,")
bad_input(unknownModel "Unknown viscosityModel type NesSun" NesSun "nuFluid 1e-6,")
bad_input(wrongDimensions "dimensions .0 2 0 0 0 0 0. provided do not match" NessSun
          "d [0 2 0 0 0 0 0] 1e-4, rho 1000, kn 100, nuFluid 1e-4,")
bad_input(solidFractionAboveOne "Solid fraction alpha.particles = .* outside .0, 1." NessSun
          "d 1e-4, rho 1000, kn 100, nuFluid 1e-4," -phiRange "(0.5 1.2)")
bad_input(solidFractionNegative "Solid fraction alpha.particles = -0.1 .* outside" NessSun
          "d 1e-4, rho 1000, kn 100, nuFluid 1e-4," -phiRange "(-0.1 0.5)")
bad_input(aboveMaxPacking "needs 0 <= alpha.particles < 0.64 .*set aboveMaxPacking cap" KriegerDougherty
          "nuFluid 1e-6," -phiRange "(0.5 0.7)")
bad_input(missingSolidFraction "solid fraction field 'alpha.solid'" NessSun
          "d 1e-4, rho 1000, kn 100, nuFluid 1e-4, phiField alpha.solid," -readAlpha)
# phiField naming a field of another class (registered, or a file) or with
# dimensions: named as such, not reported as a missing file
bad_input(solidFractionIsAVector "phiField U .*names a volVectorField .*must be a volScalarField" NessSun
          "d 1e-4, rho 1000, kn 100, nuFluid 1e-4, phiField U," -readAlpha)
add_test(NAME openfoam.badInput.solidFractionFileOfAnotherClass
         COMMAND ${check} --derive U Ucopy "s/object +U;/object Ucopy;/"
                 --expect-fail "0/Ucopy.? holds a volVectorField: the solid fraction must be a volScalarField"
                 NessSun "d 1e-4, rho 1000, kn 100, nuFluid 1e-4, phiField Ucopy," -readAlpha)
add_test(NAME openfoam.badInput.solidFractionWithDimensions
         COMMAND ${check} --derive alpha.particles alpha.dim
                 "s/object +alpha.particles;/object alpha.dim;/; s/dimensions +\\[0 0 0 0 0 0 0\\]/dimensions [0 2 -1 0 0 0 0]/"
                 --expect-fail "phiField alpha.dim .* has dimensions \\[0 2 -1 0 0 0 0\\]: a solid fraction is dimensionless"
                 NessSun "d 1e-4, rho 1000, kn 100, nuFluid 1e-4, phiField alpha.dim," -readAlpha)
bad_input(solidFractionNamedPhi "phiField cannot be 'phi'" NessSun
          "d 1e-4, rho 1000, kn 100, nuFluid 1e-4, phiField phi,")
bad_input(misspeltOptionalKeyword "Unknown keyword 'phiCC' in dictionary .*NessSunCoeffs.* \\(line 5\\)\\. Allowed for NessSun: .* phiC phiField" NessSun
          "d 1e-4, rho 1000, kn 100, nuFluid 1e-4, phiCC 0.7,")
bad_input(misspeltCommonKeyword "Unknown keyword 'nuMaxx' in dictionary .*MaronPierceCoeffs.*Allowed for MaronPierce: .* nuMax" MaronPierce
          "nuFluid 1e-6, nuMaxx 1e-3,")
bad_input(trulssonLimitsReversed "muT2 = 0.3 is below muT1 = 0.38" NessSun
          "d 1e-4, rho 1000, kn 100, nuFluid 1e-4, stressRatioLaw Trulsson, muT2 0.3,")
bad_input(nuMaxBelowTheSolvent "Entry 'nuMax' = 1e-07 .*out of range" NessSun
          "d 1e-4, rho 1000, kn 100, nuFluid 1e-6, nuMax 1e-7,")
bad_input(uniformPhiAndPhiField "Both phi .*and phiField .*are given in" NessSun
          "d 1e-4, rho 1000, kn 100, nuFluid 1e-4, phi 0.6, phiField alpha.particles,")
bad_input(uniformPhiOutOfRange "Entry 'phi' = 1.2 .*out of range" NessSun
          "d 1e-4, rho 1000, kn 100, nuFluid 1e-4, phi 1.2,")
# In a VOF phase the phase's rho is the law's: NessSunCoeffs may leave it out
# (the reference takes the phase's), and two different values are refused
add_test(NAME openfoam.NessSun.rhoOfThePhase
         COMMAND ${check} --outer "rho 1200" --entries "d 1e-4, kn 100, nuFluid 1e-4, nuMax 1e30," NessSun)
add_test(NAME openfoam.badInput.rhoDiffersFromThePhase
         COMMAND ${check} --outer "rho 1200" --expect-fail "rho 1000 in .*NessSunCoeffs.* differs from rho 1200"
                 NessSun "d 1e-4, rho 1000, kn 100, nuFluid 1e-4,")
bad_input(badAboveMaxPackingMode "aboveMaxPacking clip in .*EilersCoeffs" Eilers
          "nuFluid 1e-6, aboveMaxPacking clip,")

# writeFields: the extra fields exist, the regime index is right, and
# particlePressure * stressRatio is the shear stress
add_test(NAME openfoam.writeFields COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkWriteFields)

# aboveMaxPacking cap: cells at and above phiMax get nuMax, the others the law
add_test(NAME openfoam.homogeneousShear.capAboveMaxPacking
         COMMAND ${check} --entries "nuFluid 1e-6, nuMax 1e-3, aboveMaxPacking cap," KriegerDougherty
                 -phiRange "(0.5 0.7)")

# decomposed checks take two cores each (see tests/tutorials/CMakeLists.txt)
set_tests_properties(openfoam.homogeneousShear.parallel openfoam.strainRate.boxParallel
                     openfoam.strainRate.wedgeParallel PROPERTIES PROCESSORS 2)

# An #include'd coefficients file (demShear fit's output): the log names, for
# every coefficient, its value and where it came from (the case's file, the
# included one, the default: a partial file ran on Table I's alphaQS and the
# log named only phiC), and a key given twice in it is refused (OpenFOAM kept
# the second silently)
add_test(NAME openfoam.NessSun.coefficientSources
         COMMAND ${check} --include "alphaQS 0.3,phiC 0.58"
                 --expect-log "kn 100 \\(constant/transportProperties\\).*alphaHardC 0.021 \\(default\\)" NessSun)
add_test(NAME openfoam.NessSun.coefficientSourcesIncluded
         COMMAND ${check} --include "alphaQS 0.3,phiC 0.58"
                 --expect-log "alphaQS 0.3 \\(constant/included\\)" NessSun)
add_test(NAME openfoam.badInput.includedKeyTwice
         COMMAND ${check} --include "alphaQS 0.3,phiC 0.58,alphaQS 0.4"
                 --expect-fail "Entry 'alphaQS' is given twice in .*included.* \\(lines 2 and 4\\)" NessSun)
# A solid fraction file that exists but is empty (a write that failed on a
# full disk): named as such, not as a missing file
add_test(NAME openfoam.badInput.emptySolidFractionFile
         COMMAND ${check} --derive alpha.particles alpha.particles "s/.*//"
                 --expect-fail "alpha.particles .*exists but has no FoamFile header \\(it is empty" NessSun
                 "d 1e-4, rho 1000, kn 100, nuFluid 1e-4," -readAlpha)

# The viscosity models' correct() benchmark (the model's README figures) in
# a tiny form (a 16^3 box): it runs and prints NessSun against CrossPowerLaw
add_test(NAME bench.viscosityModels.runs
         COMMAND sh -c "out=$($0 16) && echo \"$out\" && echo \"$out\" | grep -q 'NessSun law alone' && echo \"$out\" | grep -q 'x CrossPowerLaw'"
                 ${PROJECT_SOURCE_DIR}/bench/viscosityModels)

labelQuickTests()
