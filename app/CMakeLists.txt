# The `rubble` executable: CLI subcommands, TOML scene loading and validation, run orchestration.
file(GLOB RUBBLE_APP_LIB_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(FILTER RUBBLE_APP_LIB_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(rubble_app ${RUBBLE_APP_LIB_SOURCES})
target_include_directories(rubble_app PUBLIC include)
target_link_libraries(rubble_app PUBLIC rubble_engine rubble_geometry rubble_sampling rubble_analysis CLI11::CLI11
  PRIVATE PkgConfig::TOMLPP nlohmann_json::nlohmann_json TBB::tbb)
# Plot scripts the subcommands call (overridable at run time by RUBBLE_PLOTS_DIR / RUBBLE_PLOT_PYTHON).
find_program(RUBBLE_APP_PLOT_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
target_compile_definitions(rubble_app PRIVATE RUBBLE_PLOTS_DIR="${CMAKE_SOURCE_DIR}/scripts/plots"
  RUBBLE_DEFAULT_PLOT_PYTHON="${RUBBLE_APP_PLOT_PYTHON}")
add_executable(rubble src/main.cpp)
target_link_libraries(rubble PRIVATE rubble_app TBB::tbb)
