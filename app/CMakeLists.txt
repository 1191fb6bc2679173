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
# The building-impact scene, embedded for `rubble campaign` (no file to prepare).
file(READ ${CMAKE_SOURCE_DIR}/scenes/building_impact.toml RUBBLE_BUILDING_IMPACT_SCENE)
configure_file(embedded_scenes.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/rubble/app/embedded_scenes.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenes/building_impact.toml)
target_include_directories(rubble_app PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# MPI for campaigns across machines (`mpirun -np R rubble campaign ...`), when OpenMPI is installed.
find_package(MPI COMPONENTS C)
if(MPI_C_FOUND)
  target_link_libraries(rubble_app PRIVATE MPI::MPI_C)
  target_compile_definitions(rubble_app PRIVATE RUBBLE_HAVE_MPI OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
endif()
