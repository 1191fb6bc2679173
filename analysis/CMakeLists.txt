# rubble_analysis — damage states, vulnerability values, Weibull fits, LOESS surface, exceedance,
# campaign report (PAPER.md §9-10). Needs Eigen and Boost.Math's headers (normal quantile); no engine.
file(GLOB RUBBLE_ANALYSIS_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(rubble_analysis ${RUBBLE_ANALYSIS_SOURCES})
target_include_directories(rubble_analysis PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rubble_analysis PUBLIC Eigen3::Eigen PRIVATE Boost::boost)
rubble_library(rubble_analysis analysis)
