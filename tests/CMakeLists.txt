find_package(GTest REQUIRED)
include(GoogleTest)

# The quick tier (./Alltest -quick, ctest -L quick): the unit tests
# (GoogleTest) and the bad-input tests (each a run refused with a message
# naming the key and what is allowed). Each directory's CMakeLists.txt ends
# with labelQuickTests(), which labels its tests of those names.
function(labelQuickTests)
  get_property(names DIRECTORY PROPERTY TESTS)
  foreach(t IN LISTS names)
    if(t MATCHES "badInput|badOption|^foundation\\.")
      set_property(TEST ${t} APPEND PROPERTY LABELS quick)
    endif()
  endforeach()
endfunction()

add_executable(rheologyTests
  rheology/NessSunLawTest.cpp
  rheology/StressRatioTest.cpp
  rheology/ClassicLawsTest.cpp
  rheology/FlowCurveTest.cpp
  rheology/NessSunSchemaTest.cpp
  rheology/NormalStressRatiosTest.cpp
  rheology/coefficientFiles/NessSunCoefficientsIOTest.cpp
  rheology/coefficientFiles/FoamTextTest.cpp)
target_link_libraries(rheologyTests PRIVATE rheology GTest::gtest_main)
target_compile_definitions(rheologyTests PRIVATE SVM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(rheologyTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS quick)

# The suspension balance model's algebra and the semi-analytic profiles
add_executable(migrationTests
  suspensionMigration/MigrationLawTest.cpp
  semiAnalytic/ChannelMigrationProfileTest.cpp
  semiAnalytic/PipeProfileTest.cpp
  semiAnalytic/PipeMigrationProfileTest.cpp
  semiAnalytic/SlumpPredictionTest.cpp
  semiAnalytic/TaylorCouetteMigrationProfileTest.cpp)
target_link_libraries(migrationTests PRIVATE rheology GTest::gtest_main)
target_include_directories(migrationTests PRIVATE ${PROJECT_SOURCE_DIR}/src/suspensionMigration
                           ${PROJECT_SOURCE_DIR}/src/semiAnalytic)
gtest_discover_tests(migrationTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS quick)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/demShear/CMakeLists.txt AND TARGET demShearCore)
  add_subdirectory(demShear)
endif()

# OpenFOAM checks (need ./Allwmake to have built the library; they source
# etc/bashrc themselves)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/suspensionViscosityModels/CMakeLists.txt)
  add_subdirectory(suspensionViscosityModels)
endif()

# The suspensionMigration function object in OpenFOAM: bad inputs
add_subdirectory(suspensionMigration)

# The plugRelaxation fvOption: bad inputs
add_subdirectory(plugRelaxation)

# Tutorials (coarse, through their Allrun)
add_subdirectory(tutorials)

# The foundation: bin/prepare's messages in bad environments
add_subdirectory(foundation)
