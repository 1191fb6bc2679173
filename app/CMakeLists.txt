# The `rubble` executable: CLI subcommands, TOML scene loading and validation, run orchestration.
file(GLOB RUBBLE_APP_LIB_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(FILTER RUBBLE_APP_LIB_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(rubble_app ${RUBBLE_APP_LIB_SOURCES})
target_include_directories(rubble_app PUBLIC include)
target_link_libraries(rubble_app PUBLIC rubble_engine rubble_geometry
  PRIVATE PkgConfig::TOMLPP nlohmann_json::nlohmann_json TBB::tbb)
add_executable(rubble src/main.cpp)
target_link_libraries(rubble PRIVATE rubble_app CLI11::CLI11 TBB::tbb)
