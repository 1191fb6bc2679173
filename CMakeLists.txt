# rubble — CPU DEM–FEM solver for debris avalanches on RC buildings (see README.md, DESIGN.md).
cmake_minimum_required(VERSION 3.20)
project(rubble VERSION 0.1.0 LANGUAGES C CXX)

option(RUBBLE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RUBBLE_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(RUBBLE_NATIVE "Optimise for the build machine's CPU (-march=native)" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_compile_options(-Wall -Wextra)
if(RUBBLE_NATIVE)
  add_compile_options(-march=native)
  # GCC 12's AVX-512 intrinsics start from _mm512_undefined_pd(), which -Wmaybe-uninitialized reports
  # once inlined wherever Eigen's vector code lands (GCC bug 105593, fixed in 13): a false positive in
  # a system header, so that warning is off for GCC < 13 with -march=native.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
# Release: -O3 without -ffast-math (bitwise reproducibility and NaN detection rely on IEEE semantics);
# -fno-math-errno only drops the errno branch after each sqrt (same results, ~7 % in the pair kernel).
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG -fno-math-errno")

list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(OpenVDB REQUIRED)
find_package(CGAL REQUIRED)
find_package(Boost REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)

# Static libraries: one binary, no interposition cost in hot loops (some find modules set this ON).
set(BUILD_SHARED_LIBS OFF CACHE BOOL "" FORCE)

# `cmake --install` gives headers, libraries, `rubble`, the plot scripts and a CMake package
# (find_package(rubble), targets rubble::engine, rubble::app, ...; docs/library.md). Each library
# folder calls rubble_library(): the rubble::<name> alias in the build tree, the same name exported,
# C++20 in the interface, its include/ installed. add_compile_options (-march=native, warnings) stay
# out of the exported interface.
include(GNUInstallDirs)
function(rubble_library target name)
  add_library(rubble::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_compile_features(${target} INTERFACE cxx_std_20)
  else()
    target_compile_features(${target} PUBLIC cxx_std_20)
  endif()
  install(TARGETS ${target} EXPORT rubbleTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

add_subdirectory(materials)
add_subdirectory(engine)
add_subdirectory(geometry)
add_subdirectory(sampling)
add_subdirectory(analysis)
add_subdirectory(app)

# The plot scripts the subcommands run: <prefix>/share/rubble/plots, which an installed `rubble`
# finds beside itself (app/src/plot_script.cpp).
install(DIRECTORY scripts/plots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rubble/plots
  FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
include(CMakePackageConfigHelpers)
set(RUBBLE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/rubble)
install(EXPORT rubbleTargets NAMESPACE rubble:: DESTINATION ${RUBBLE_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/rubbleConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/rubbleConfig.cmake
  INSTALL_DESTINATION ${RUBBLE_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rubbleConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rubbleConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/rubbleConfigVersion.cmake
  DESTINATION ${RUBBLE_INSTALL_CMAKEDIR})

if(RUBBLE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RUBBLE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
