# the test files mirror the folders of src/demShear, one per source file that
# holds logic of its own (CellGrid and Initialise are tested through their
# users: NeighbourListTest's brute-force pair search, CorrelationTest's cell
# search, and every whole run)
add_executable(demShearTests
  state/BoxTest.cpp state/NeighbourListTest.cpp
  physics/PairForcesTest.cpp physics/ForceFieldThreadsTest.cpp
  analysis/StressTest.cpp analysis/CorrelationTest.cpp analysis/MicrostructureTest.cpp
  io/CoefficientsFileTest.cpp io/ConfigTest.cpp io/FilesTest.cpp
  SimulationTest.cpp calibration/SweepTest.cpp calibration/FitTest.cpp
  calibration/RatioFitTest.cpp calibration/RheometerDataTest.cpp)
target_include_directories(demShearTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(demShearTests PRIVATE SVM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(demShearTests PRIVATE demShearCore GTest::gtest_main)
# ctest runs tests side by side: one OpenMP thread each unless a test sets more
gtest_discover_tests(demShearTests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ENVIRONMENT OMP_NUM_THREADS=1 LABELS quick)

# Bad input: a clear message and a non-zero exit
set(ds $<TARGET_FILE:demShear>)
function(bad_run name pattern)
  add_test(NAME demShear.badInput.${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expectError "${pattern}" ${ds} run --quiet ${ARGN})
endfunction()
bad_run(phiTooHigh "--phi must lie in \\(0, 0.74\\)" --phi 0.8)
bad_run(tooFewParticles "--particles must be >= 2, got 1" --particles 1)
bad_run(nonPositiveRate "--gamma-dot-hat must lie in \\(0, 1\\].*got 0" --gamma-dot-hat 0)
bad_run(negativeViscosity "--eta-hat must be >= 0, got -1" --eta-hat -1)
bad_run(negativeFriction "--friction must be >= 0, got -1" --friction -1)
bad_run(unknownKey "bad.toml:4: run.strian: unknown key" --config ${CMAKE_CURRENT_SOURCE_DIR}/inputs/bad.toml)
bad_run(badValueInFile "negative.toml:2: contact.friction must be >= 0, got -1" --config ${CMAKE_CURRENT_SOURCE_DIR}/inputs/negative.toml)
bad_run(badNormalLubricationFlag "--normal-lubrication: .*not in \\{implicit,explicit\\}" --normal-lubrication bogus)
bad_run(badNormalLubricationInFile "badNormal.toml:2: lubrication.normal must be \"implicit\" or \"explicit\", got \"semi-implicit\"" --config ${CMAKE_CURRENT_SOURCE_DIR}/inputs/badNormal.toml)
bad_run(badTangentialLubricationFlag "--tangential-lubrication: .*not in \\{surface,centres,none\\}" --tangential-lubrication centre)
bad_run(unknownPreset "--preset must be one of \"NessSun2015\", got \"Ness\"" --preset Ness)
bad_run(rateAboveTheSoftLimit "--gamma-dot-hat must lie in \\(0, 1\\]: at gammaDotHat = 1 a contact is sheared" --gamma-dot-hat 10 --strain 3)
bad_run(configIsAFolder "inputs: is a folder, not a TOML settings file" --config ${CMAKE_CURRENT_SOURCE_DIR}/inputs)
bad_run(duplicateSeeds "--seeds: 1 is listed twice" --seeds 1,1)
bad_run(unwritableOutput "cannot create the output folder /proc/demShear-out: No such file or directory" --output /proc/demShear-out --particles 50 --strain 0.05 --transient-strain 0)
bad_run(overAnInterruptedRun "interrupted/checkpoint.bin holds an interrupted run: continue it with --restart .*, or start again with --overwrite" --output ${CMAKE_CURRENT_SOURCE_DIR}/inputs/interrupted --particles 50 --strain 0.01 --transient-strain 0)
bad_run(overAFinishedRun "finished/summary.json holds a finished run: choose another --output, or replace it with --overwrite" --output ${CMAKE_CURRENT_SOURCE_DIR}/inputs/finished --particles 50 --strain 0.01 --transient-strain 0)
add_test(NAME demShear.badInput.duplicateSweepPoint
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expectError "duplicatePhi.toml:2: sweep.phi: 0.5 is listed twice" ${ds} sweep ${CMAKE_CURRENT_SOURCE_DIR}/inputs/duplicatePhi.toml)
bad_run(notANumber "--phi must be a number, got 0.5x" --phi 0.5x)
bad_run(notABoolean "--lubrication-torque must be true or false, got maybe" --lubrication-torque maybe)
bad_run(moreThanTheMachinesMemory "1000000000 particles at phi 0.56 need about .* GB .*more than this machine's" --particles 1000000000)
bad_run(cellGridOfADiluteBox "2000 particles at phi 1e-09 need about .* GB for the cell grid of the box" --phi 1e-9)
bad_run(noAveragedSamples "sampleStrain \\(default\\) leaves fewer than 10 samples in the averaged strain" --strain 1 --transient-strain 0.98)
add_test(NAME demShear.badInput.verifyWithoutRows
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expectError "headerOnly.csv: no data rows \\(a header only\\): the table is empty" ${ds} verify --coeffs ${CMAKE_CURRENT_SOURCE_DIR}/inputs/headerOnly.csv --table ${CMAKE_CURRENT_SOURCE_DIR}/inputs/headerOnly.csv)
add_test(NAME demShear.badInput.verifyNegativeTolerance
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expectError "--tolerance must be a finite number >= 0" ${ds} verify --coeffs ${CMAKE_CURRENT_SOURCE_DIR}/inputs/headerOnly.csv --table ${CMAKE_CURRENT_SOURCE_DIR}/inputs/headerOnly.csv --tolerance -1)
bad_run(notACheckpoint "--restart .*: not a demShear checkpoint" --restart ${CMAKE_CURRENT_SOURCE_DIR}/inputs/bad.toml)

# Sweeps across MPI ranks: the same table as without MPI
if(DEMSHEAR_WITH_MPI)
  add_test(NAME demShear.sweep.mpiRanksGiveTheSameTable
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpiSweep ${ds} ${CMAKE_CURRENT_SOURCE_DIR}/inputs/tinySweep.toml)
  set_tests_properties(demShear.sweep.mpiRanksGiveTheSameTable PROPERTIES TIMEOUT 600
                       ENVIRONMENT "OMP_NUM_THREADS=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()

# demShear microstructure: what it cannot read is named
add_test(NAME demShear.badInput.microstructureNoRun
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expectError "nowhere: neither a run folder \\(summary.json\\) nor a sweep folder \\(points/\\)" ${ds} microstructure nowhere)
add_test(NAME demShear.badInput.microstructureNotASummary
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expectError "bad.toml: not a demShear summary" ${ds} microstructure ${CMAKE_CURRENT_SOURCE_DIR}/inputs/bad.toml)

# a table or coefficients file that holds nothing, or a row twice: refused
set(in ${CMAKE_CURRENT_SOURCE_DIR}/inputs)
add_test(NAME demShear.badInput.fitWithoutRows
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expectError "headerOnly.csv: no data rows .*the table is empty" ${ds} fit --table ${in}/headerOnly.csv --fit alphaHardF)
# the normal stress ratios: asked for (--ratios linear) of a table without
# them, refused; the inertial rows alone cannot constrain them
add_test(NAME demShear.badInput.fitRatiosWithoutColumns
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expectError "twoRows.csv has no lambda2, lambda3 values .*--ratios linear needs them" ${ds} fit --table ${in}/twoRows.csv --ratios linear)
add_test(NAME demShear.badInput.fitRatiosInertialOnly
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expectError "0 point\\(s\\) of the table have lambda2, lambda3 and St <= 0.01" ${ds} fit --table ${in}/ratioLines.csv --ratios constant --ratio-st-max 0.01)
# demShear coeffs: the file's values by the strict reader, Table I's for
# the keys it leaves out (phiC058.coeffs sets phiC 0.58 only)
add_test(NAME demShear.coeffs.getsTheFilesValues
         COMMAND sh -c "test \"$($0 coeffs --coeffs $1 --get phiC,alphaK,mu0 | tr '\\n' ' ')\" = '0.58 0.3 0.38 '" ${ds} ${in}/phiC058.coeffs)
add_test(NAME demShear.badInput.coeffsUnknownKey
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expectError "unknown coefficient phiMax" ${ds} coeffs --coeffs ${in}/phiC058.coeffs --get phiMax)
# verify --csv: the law's sigma and P at each point (literal values of an
# independent transcription) and model/data - 1 (by hand)
add_test(NAME demShear.verify.csv COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkVerifyCsv ${ds} ${in}/literalPoints.csv)
# fit and verify on dimensional (rheometer) data: fitted back, written,
# verified; a table and data at once refused
add_test(NAME demShear.fit.rheometerRoundTrip
         COMMAND sh -c "d=$(mktemp -d) && $0 fit --data $1 --fit alphaHardF,phiC --output $d/c > $d/fit.txt && grep -q 'etaFluid 0.001 Pa s' $d/c && $0 verify --coeffs $d/c --data $1 --tolerance 0.1; s=$?; rm -rf $d; exit $s" ${ds} ${in}/rheometerKnown.csv)
add_test(NAME demShear.badInput.fitTableAndData
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expectError "--table excludes --data" ${ds} fit --table ${in}/twoRows.csv --data ${in}/rheometerKnown.csv --fit phiC)
add_test(NAME demShear.badInput.fitDegenerate
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expectError "alphaQS: sigma and P at these state points do not depend on it" ${ds} fit --data ${in}/rheometerKnown.csv --fit alphaHardF,alphaQS)
add_test(NAME demShear.badInput.fitOnePhi
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expectError "alphaHardF and phiC: correlation -0.99" ${ds} fit --data ${in}/rheometerOnePhi.csv --fit alphaHardF,phiC)
add_test(NAME demShear.badInput.fitDuplicateRow
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expectError "duplicateRow.csv:4: the state point phi=0.5.* is already on line 2" ${ds} fit --table ${in}/duplicateRow.csv --fit alphaHardF)
add_test(NAME demShear.badInput.verifyCommentsOnlyCoefficients
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expectError "commentsOnly.coeffs:1: sets no coefficient" ${ds} verify --coeffs ${in}/commentsOnly.coeffs --table ${in}/twoRows.csv --tolerance 100)
add_test(NAME demShear.badInput.verifyEmptyCoefficients
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/expectError "empty.coeffs:1: sets no coefficient" ${ds} verify --coeffs ${in}/empty.coeffs --table ${in}/twoRows.csv --tolerance 100)
# the paper's preset is a lubrication model: a dry run contradicts it (it
# ran dry and its summary said preset NessSun2015)
bad_run(presetWithoutLubrication "--no-lubrication = false contradicts --preset \"NessSun2015\", which sets lubrication = true" --preset NessSun2015 --no-lubrication)
# demShear bench (bench/README.md's figures) in a tiny form: it runs and
# prints every case of its table
add_test(NAME demShear.bench.runs
         COMMAND sh -c "out=$($0 bench --steps 20 --particles 300 --repeats 1) && echo \"$out\" && echo \"$out\" | grep -q 'lubricated explicit, 1 thread' && echo \"$out\" | grep -q 'dry, 1 thread'" ${ds})
# bench/lammpsCompare (bench/README.md's LAMMPS figures) in a short form
add_test(NAME bench.lammpsCompare.runs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/checkLammpsCompare)
set_tests_properties(bench.lammpsCompare.runs PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

labelQuickTests()
