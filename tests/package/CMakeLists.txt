# A program of someone else's: built out of tree against an installed rubble (tests/CMakeLists.txt's
# Package test installs the build into a prefix, then configures this with CMAKE_PREFIX_PATH=prefix).
cmake_minimum_required(VERSION 3.20)
project(rubble_package_check LANGUAGES C CXX)
find_package(rubble 0.1 REQUIRED)
add_executable(rubble_package_check main.cpp)
target_link_libraries(rubble_package_check PRIVATE rubble::app)
