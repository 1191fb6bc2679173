# rubble_engine — time stepping: state, pipeline, contact search, DEM, energy, HDF5/XDMF output.
# OpenVDB is included only by src/search/vdb_*.cpp, header-only (its tree nodes; see
# src/search/vdb_tree.hpp for why libopenvdb.so is not linked), HDF5 only by src/io/h5_*.cpp.
file(GLOB_RECURSE RUBBLE_ENGINE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(rubble_engine ${RUBBLE_ENGINE_SOURCES})
target_include_directories(rubble_engine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE $<TARGET_PROPERTY:OpenVDB::openvdb,INTERFACE_INCLUDE_DIRECTORIES>)
# HDF5::HDF5 (FindHDF5's target: libhdf5 and what it needs, its include dir) rather than the
# variables, so that the installed package names it (rubbleConfig.cmake finds HDF5 again).
target_link_libraries(rubble_engine
  PUBLIC rubble_materials Eigen3::Eigen TBB::tbb
  PRIVATE HDF5::HDF5 nlohmann_json::nlohmann_json)
# GCC 12's AVX-512 intrinsics start from _mm512_undefined_pd(), which -Wuninitialized reports once
# inlined (a false positive, gone in GCC 13; -Wmaybe-uninitialized is handled at the top level); the
# SIMD contact kernel and the SIMD hexahedron kernel are the users.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  set_source_files_properties(src/dem/pair_forces.cpp src/fem/hexahedron_forces.cpp PROPERTIES COMPILE_OPTIONS "-Wno-uninitialized")
endif()
# The build's identity (build_info.hpp): the commit header is rewritten at every build when the commit
# changes (cmake/build_info.cmake), and only src/build_info.cpp reads it and the definitions below.
set(RUBBLE_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(rubble_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${RUBBLE_GENERATED_DIR}/rubble_build_commit.hpp
          -P ${CMAKE_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${RUBBLE_GENERATED_DIR}/rubble_build_commit.hpp
  COMMENT "Reading the git commit")
add_dependencies(rubble_engine rubble_build_commit)
target_include_directories(rubble_engine PRIVATE ${RUBBLE_GENERATED_DIR})
set_source_files_properties(src/build_info.cpp PROPERTIES COMPILE_DEFINITIONS
  "RUBBLE_VERSION=\"${PROJECT_VERSION}\";RUBBLE_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\";RUBBLE_COMPILER=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\"")
rubble_library(rubble_engine engine)
