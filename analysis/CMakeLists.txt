# rubble_analysis — damage states, vulnerability values, Weibull fits, LOESS surface, exceedance,
# campaign report (PAPER.md §9-10). Needs Eigen and Boost.Math's headers (normal quantile); no engine.
file(GLOB RUBBLE_ANALYSIS_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(rubble_analysis ${RUBBLE_ANALYSIS_SOURCES})
target_include_directories(rubble_analysis PUBLIC include)
target_link_libraries(rubble_analysis PUBLIC Eigen3::Eigen PRIVATE Boost::boost)
# GCC 12 reports -Wmaybe-uninitialized inside avx512fintrin.h (_mm512_undefined_pd, GCC bug 105593)
# wherever Eigen's dynamic-size products, QR and SVD are inlined under -march=native (here: the LM
# solver, the Weibull fit, LOESS): a false positive in a system header, silenced for this library only
# (the engine does the same for its pair kernel).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(rubble_analysis PRIVATE -Wno-maybe-uninitialized)
endif()
