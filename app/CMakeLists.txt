# The `rubble` executable: CLI subcommands, TOML scene loading and validation, run orchestration.
file(GLOB RUBBLE_APP_LIB_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(FILTER RUBBLE_APP_LIB_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(rubble_app ${RUBBLE_APP_LIB_SOURCES})
target_include_directories(rubble_app PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# toml++ and nlohmann/json are in public headers (scene_loader.hpp, run_command.hpp): public, so that
# a program including them gets toml++'s TOML_HEADER_ONLY=0 / TOML_SHARED_LIB=1 like the library.
target_link_libraries(rubble_app PUBLIC rubble_engine rubble_geometry rubble_sampling rubble_analysis CLI11::CLI11
  PkgConfig::TOMLPP nlohmann_json::nlohmann_json PRIVATE TBB::tbb)
# Plot scripts the subcommands call: RUBBLE_PLOTS_DIR at run time, else <exe dir>/../share/rubble/plots
# (an installed `rubble`), else this source tree's (overridable at run time by RUBBLE_PLOT_PYTHON too).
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
# rubbleConfig.cmake then finds MPI again (RUBBLE_WITH_MPI).
find_package(MPI COMPONENTS C)
set(RUBBLE_WITH_MPI OFF PARENT_SCOPE)
if(MPI_C_FOUND)
  target_link_libraries(rubble_app PRIVATE MPI::MPI_C)
  target_compile_definitions(rubble_app PRIVATE RUBBLE_HAVE_MPI OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
  set(RUBBLE_WITH_MPI ON PARENT_SCOPE)
endif()
rubble_library(rubble_app app)
add_executable(rubble::rubble ALIAS rubble)
install(TARGETS rubble EXPORT rubbleTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
