find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)

# Everything but main, so that the tests link the same code
add_library(demShearCore STATIC
  Simulation.cpp
  Sweep.cpp
  analysis/Fit.cpp
  physics/ForceField.cpp
  io/Config.cpp)
target_include_directories(demShearCore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(demShearCore PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json
                      PkgConfig::TOMLPP rheology)
target_compile_options(demShearCore PUBLIC -O3)

add_executable(demShear main.cpp)
target_link_libraries(demShear PRIVATE demShearCore CLI11::CLI11)
