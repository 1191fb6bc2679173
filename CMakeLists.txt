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

add_subdirectory(materials)
add_subdirectory(engine)
add_subdirectory(geometry)
add_subdirectory(sampling)
add_subdirectory(analysis)
add_subdirectory(app)

if(RUBBLE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RUBBLE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
