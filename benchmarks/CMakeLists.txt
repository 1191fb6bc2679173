# Google Benchmark programs (`make bench`); peers/ holds the LIGGGHTS and YADE comparisons.
file(GLOB RUBBLE_BENCH_SOURCES CONFIGURE_DEPENDS *.cpp)
foreach(src ${RUBBLE_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE rubble_app rubble_engine rubble_geometry
    benchmark::benchmark TBB::tbb)
endforeach()
