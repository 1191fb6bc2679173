# rubble_sampling — distributions, Sobol, MCS, LHS, GF-discrepancy point selection, D_GF
# (PAPER.md §2-3). Boost.Math/Random headers, CGAL's k-d tree inside one .cpp, TBB; no engine.
file(GLOB RUBBLE_SAMPLING_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(rubble_sampling ${RUBBLE_SAMPLING_SOURCES})
target_include_directories(rubble_sampling PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rubble_sampling PUBLIC Eigen3::Eigen PRIVATE Boost::boost CGAL::CGAL TBB::tbb)
rubble_library(rubble_sampling sampling)
