# ctest -L package: `cmake --install` the build tree into a fresh prefix, check what was installed,
# build this folder's program against it (find_package(rubble)) and run a scene through the C++ API,
# then check that the installed `rubble` takes its plot scripts from <prefix>/share/rubble/plots.
# Run as cmake -DBUILD_DIR= -DPROJECT_DIR= -DWORK_DIR= -DSCENE= -DCXX= -DCC= -DGENERATOR= [-DLAUNCHER=]
# -DLIBDIR= -DBINDIR= -DINCLUDEDIR= -DDATADIR= (the build's GNUInstallDirs folders) -P.
# Needs the libraries and `rubble` built (ctest runs after the build).
cmake_minimum_required(VERSION 3.20)

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run_step("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

# What was installed: the package files, headers without the build tree's generated ones, the plots.
foreach(f ${LIBDIR}/cmake/rubble/rubbleConfig.cmake
          ${LIBDIR}/cmake/rubble/rubbleConfigVersion.cmake
          ${LIBDIR}/cmake/rubble/rubbleTargets.cmake
          ${LIBDIR}/librubble_engine.a ${LIBDIR}/librubble_app.a
          ${BINDIR}/rubble
          ${INCLUDEDIR}/rubble/app/scene_loader.hpp
          ${INCLUDEDIR}/rubble/engine/scene.hpp
          ${DATADIR}/rubble/plots/plot_impact.py)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${prefix}/${f}")
  endif()
endforeach()
if(EXISTS ${prefix}/${INCLUDEDIR}/rubble/app/embedded_scenes.hpp)
  message(FATAL_ERROR "the generated (private) embedded_scenes.hpp was installed")
endif()
file(GLOB targets_files ${prefix}/${LIBDIR}/cmake/rubble/rubbleTargets*.cmake)
get_filename_component(source_dir ${PROJECT_DIR}/../.. ABSOLUTE)
foreach(f ${targets_files})
  file(READ ${f} text)
  foreach(bad "-march" "${source_dir}/" "${BUILD_DIR}/")
    string(FIND "${text}" "${bad}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${f} names ${bad}: the exported interface must not")
    endif()
  endforeach()
endforeach()

# Someone else's project: configure, build, run.
set(launcher)
if(LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run_step("configuring tests/package against ${prefix}" ${CMAKE_COMMAND} -S ${PROJECT_DIR} -B ${WORK_DIR}/build
  -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix}
  -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_C_COMPILER=${CC} ${launcher})
run_step("building tests/package" ${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run_step("rubble_package_check" ${WORK_DIR}/build/rubble_package_check ${SCENE} ${WORK_DIR}/run)
message(STATUS "${step_output}")
if(NOT EXISTS ${WORK_DIR}/run/summary.json)
  message(FATAL_ERROR "no ${WORK_DIR}/run/summary.json")
endif()

# The installed `rubble` finds its plot scripts beside itself: `rubble mesh` with an interpreter that
# only echoes its arguments (the script's path first), RUBBLE_PLOTS_DIR unset.
run_step("installed rubble mesh" ${CMAKE_COMMAND} -E env --unset=RUBBLE_PLOTS_DIR RUBBLE_PLOT_PYTHON=/bin/echo
  ${prefix}/${BINDIR}/rubble mesh --set mesh.element_size=0.5 --out ${WORK_DIR}/mesh --quiet)
file(REAL_PATH ${prefix}/${DATADIR}/rubble/plots plots)
string(FIND "${step_output}" "${plots}/plot_mesh.py" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the installed rubble did not run ${plots}/plot_mesh.py; it ran: ${step_output}")
endif()
message(STATUS "installed rubble runs ${plots}/plot_mesh.py")
