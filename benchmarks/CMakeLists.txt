# Google Benchmark programs (`make bench`); peers/ holds the LIGGGHTS and YADE comparisons.
file(GLOB RUBBLE_BENCH_SOURCES CONFIGURE_DEPENDS *.cpp)
foreach(src ${RUBBLE_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE rubble_app rubble_engine rubble_geometry rubble_sampling
    benchmark::benchmark TBB::tbb)
endforeach()
target_include_directories(study_dt_error PRIVATE ${CMAKE_SOURCE_DIR}/tests/validation)
# The same memory probe twice: through the whole pipeline, and over the DEM kernels alone (no FE
# code linked in: benchmarks/study_dem_memory.py checks the symbols).
target_include_directories(bench_dem_memory PRIVATE ${CMAKE_SOURCE_DIR}/tests/validation)
add_executable(bench_dem_memory_kernels bench_dem_memory.cpp)
target_compile_definitions(bench_dem_memory_kernels PRIVATE RUBBLE_KERNELS_ONLY)
target_include_directories(bench_dem_memory_kernels PRIVATE ${CMAKE_SOURCE_DIR}/tests/validation)
target_link_libraries(bench_dem_memory_kernels PRIVATE rubble_engine rubble_geometry TBB::tbb)
target_include_directories(study_fe_resolution PRIVATE ${CMAKE_SOURCE_DIR}/tests/validation)
target_include_directories(bench_pipeline_overhead PRIVATE ${CMAKE_SOURCE_DIR}/tests/validation)
target_compile_definitions(bench_coupling PRIVATE RUBBLE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_compile_definitions(bench_pipeline_overhead PRIVATE RUBBLE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_include_directories(study_coupling_dt PRIVATE ${CMAKE_SOURCE_DIR}/tests/validation)
