# Non-OpenFOAM C++ of the project: the plain constitutive law (header-only),
# demShear and the GoogleTest suites. The OpenFOAM library is built by wmake
# (./Allwmake builds both); OpenFOAM case checks are registered here as ctest
# tests too, so that `ctest` runs everything.
cmake_minimum_required(VERSION 3.18)
project(suspension LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

# The constitutive law, once, as plain C++
add_library(rheology INTERFACE)
target_include_directories(rheology INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src/rheology)

# The tutorials' semi-analytic solutions
add_subdirectory(src/semiAnalytic)

option(SUSPENSION_BUILD_DEMSHEAR "Build the demShear DEM" ON)
if(SUSPENSION_BUILD_DEMSHEAR AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/demShear/CMakeLists.txt)
  add_subdirectory(src/demShear)
endif()

enable_testing()
add_subdirectory(tests)
