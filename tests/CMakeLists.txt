# GoogleTest suites: unit (fast), validation (analytic/published results; label "validation"),
# cli (command-line contracts and exit codes, run against the built `rubble`).
include(GoogleTest)
# Debian's interpreter, which has python3-h5py and python3-matplotlib (scripts/plots).
find_program(RUBBLE_PLOT_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
function(rubble_test_suite name dir labels)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(srcs)
    add_executable(${name} ${srcs})
    target_link_libraries(${name} PRIVATE rubble_app rubble_engine rubble_geometry
      GTest::gtest_main nlohmann_json::nlohmann_json TBB::tbb ${HDF5_C_LIBRARIES})
    target_include_directories(${name} PRIVATE ${HDF5_INCLUDE_DIRS} ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${name} PRIVATE
      RUBBLE_BINARY="$<TARGET_FILE:rubble>" RUBBLE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
      RUBBLE_PLOT_PYTHON="${RUBBLE_PLOT_PYTHON}")
    gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
  endif()
endfunction()
rubble_test_suite(rubble_unit_tests unit "unit")
rubble_test_suite(rubble_validation_tests validation "validation")
rubble_test_suite(rubble_cli_tests cli "cli")
# The docs do not rot: every `rubble` command, option and scene key that README.md and docs/*.md
# show exists in the built executable, and every scene key is documented (label "docs", seconds).
add_test(NAME DocsShowOnlyWhatExists
         COMMAND ${RUBBLE_PLOT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py
                 --rubble $<TARGET_FILE:rubble> --source ${CMAKE_SOURCE_DIR})
set_tests_properties(DocsShowOnlyWhatExists PROPERTIES LABELS "docs" TIMEOUT 120)
