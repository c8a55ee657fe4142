find_package(CLI11 CONFIG REQUIRED)
add_executable(suspensionProfiles suspensionProfiles.cpp)
target_link_libraries(suspensionProfiles PRIVATE rheology CLI11::CLI11)
target_include_directories(suspensionProfiles PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/src/suspensionMigration)
