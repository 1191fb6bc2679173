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
    # The suites run the `rubble` executable (RUBBLE_BINARY) and compare with the build they link:
    # building a suite builds that executable too, so both name the same commit.
    add_dependencies(${name} rubble)
    gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
  endif()
endfunction()
rubble_test_suite(rubble_unit_tests unit "unit")
rubble_test_suite(rubble_validation_tests validation "validation")
rubble_test_suite(rubble_cli_tests cli "cli")
# The installed package (label "package"): cmake --install into build/tests/package/prefix, an
# out-of-tree program built against it with find_package(rubble), a scene run through the C++ API.
add_test(NAME Package.InstallBuildAgainstAndRun
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DPROJECT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/package
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package -DSCENE=${CMAKE_SOURCE_DIR}/scenes/packing.toml
    -DCXX=${CMAKE_CXX_COMPILER} -DCC=${CMAKE_C_COMPILER} -DGENERATOR=${CMAKE_GENERATOR}
    -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} -DLIBDIR=${CMAKE_INSTALL_LIBDIR} -DBINDIR=${CMAKE_INSTALL_BINDIR}
    -DINCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR} -DDATADIR=${CMAKE_INSTALL_DATADIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/package/package_test.cmake)
set_tests_properties(Package.InstallBuildAgainstAndRun PROPERTIES LABELS "package" TIMEOUT 600)

# ParaView's own readers on fields.xdmf (tests/paraview/paraview_check.py, label "paraview"): the
# probe file of known values, then real runs. The script runs itself under pvpython; without one it
# reports itself skipped (exit 77). scripts/install-deps.sh --paraview installs ParaView.
add_executable(rubble_fields_probe paraview/fields_probe.cpp)
target_link_libraries(rubble_fields_probe PRIVATE rubble_engine)
find_program(RUBBLE_PVPYTHON pvpython)
if(NOT RUBBLE_PVPYTHON)
  message(STATUS "pvpython not found: the ParaView check (ctest -L paraview) will report itself skipped")
endif()
add_test(NAME ParaviewCheck.FieldsLandWhereTheirLabelsSay
  COMMAND ${RUBBLE_PLOT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/paraview/paraview_check.py
    "--pvpython=$<$<BOOL:${RUBBLE_PVPYTHON}>:${RUBBLE_PVPYTHON}>" --probe $<TARGET_FILE:rubble_fields_probe>
    --rubble $<TARGET_FILE:rubble> --source ${CMAKE_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/paraview_check)
set_tests_properties(ParaviewCheck.FieldsLandWhereTheirLabelsSay PROPERTIES LABELS "paraview" SKIP_RETURN_CODE 77 TIMEOUT 300)

# The docs do not rot: every `rubble` command, option and scene key that README.md and docs/*.md
# show exists in the built executable, and every scene key is documented (label "docs", seconds).
add_test(NAME DocsShowOnlyWhatExists
         COMMAND ${RUBBLE_PLOT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py
                 --rubble $<TARGET_FILE:rubble> --source ${CMAKE_SOURCE_DIR})
set_tests_properties(DocsShowOnlyWhatExists PROPERTIES LABELS "docs" TIMEOUT 120)

# The stability suite (scenes/stability/cases.toml, label "validation"): each stiff or extreme case
# as its own test, held to its stated outcome by scripts/stability_suite.py (one thread a case).
set(RUBBLE_STABILITY_CASES ${CMAKE_SOURCE_DIR}/scenes/stability/cases.toml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${RUBBLE_STABILITY_CASES})
file(STRINGS ${RUBBLE_STABILITY_CASES} stability_names REGEX "^name = \"")
foreach(line ${stability_names})
  string(REGEX REPLACE "^name = \"([^\"]+)\".*" "\\1" case_name "${line}")
  add_test(NAME Stability.${case_name}
           COMMAND ${RUBBLE_PLOT_PYTHON} ${CMAKE_SOURCE_DIR}/scripts/stability_suite.py --rubble $<TARGET_FILE:rubble>
                   --out ${CMAKE_CURRENT_BINARY_DIR}/stability --threads 1 --case ${case_name})
  set_tests_properties(Stability.${case_name} PROPERTIES LABELS "validation" TIMEOUT 300)
endforeach()
