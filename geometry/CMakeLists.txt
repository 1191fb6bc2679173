# rubble_geometry — plain meshes, packings and surfaces (CGAL stays inside src/cgal_*.cpp).
file(GLOB_RECURSE RUBBLE_GEOMETRY_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(rubble_geometry ${RUBBLE_GEOMETRY_SOURCES})
target_include_directories(rubble_geometry PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rubble_geometry PUBLIC Eigen3::Eigen PRIVATE TBB::tbb CGAL::CGAL)
rubble_library(rubble_geometry geometry)
