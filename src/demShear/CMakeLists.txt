find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)

# Everything but main, so that the tests link the same code
add_library(demShearCore STATIC
  Simulation.cpp
  calibration/Sweep.cpp
  calibration/Fit.cpp
  calibration/RatioFit.cpp
  calibration/RheometerData.cpp
  commands/Bench.cpp
  commands/Microstructure.cpp
  physics/ForceField.cpp
  io/Config.cpp
  io/Results.cpp
  io/Checkpoint.cpp
  Ranks.cpp)
target_include_directories(demShearCore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(demShearCore PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json
                      PkgConfig::TOMLPP rheology)
target_compile_options(demShearCore PUBLIC -O3)

# MPI for `mpirun demShear sweep` (optional: without it sweeps use the cores of one machine)
option(DEMSHEAR_MPI "split demShear sweeps across MPI ranks when MPI is found" ON)
if(DEMSHEAR_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
if(DEMSHEAR_MPI AND MPI_CXX_FOUND)
  target_compile_definitions(demShearCore PUBLIC DEMSHEAR_WITH_MPI)
  target_link_libraries(demShearCore PUBLIC MPI::MPI_CXX)
  message(STATUS "demShear: sweeps across MPI ranks (MPI ${MPI_CXX_VERSION})")
  set(DEMSHEAR_WITH_MPI ON CACHE INTERNAL "demShear built with MPI")
else()
  set(DEMSHEAR_WITH_MPI OFF CACHE INTERNAL "demShear built with MPI")
  message(STATUS "demShear: built without MPI (sweeps use the cores of one machine)")
endif()

add_executable(demShear main.cpp commands/Run.cpp commands/Calibration.cpp)
target_link_libraries(demShear PRIVATE demShearCore CLI11::CLI11)
