# IceLattice test suite: `ctest --test-dir build`. The tests are Python scripts run by
# Debian's /usr/bin/python3 (it sees python3-lammps, numpy and matplotlib).
find_program(ICE_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT ICE_PYTHON)
  find_program(ICE_PYTHON NAMES python3 REQUIRED)
endif()

set(ICE_TESTS stress_atom coulomb uniaxial energy break cracks restart mpi bad_input viscoelastic viscoelastic_lattice clear energy_balance indenter indentation stability buoyancy extremes contact handover ridge ridge_layer similarity sustained field silent softening gf_material indenter3d lattice3d flexure 3d_invariance slope standoff fragments lammps_tools)
set(_mpi_env "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
if(ICELATTICE_TEST_LMP)
  # the same tests against another LAMMPS, which loads the plugin with `plugin load`
  set(_lmp_env "ICE_LMP=${CMAKE_CURRENT_SOURCE_DIR}/lmp_with_plugin.py;ICE_TEST_LMP=${ICELATTICE_TEST_LMP};ICE_TEST_PLUGIN=$<TARGET_FILE:icelatticeplugin>")
else()
  set(_lmp_env "ICE_LMP=$<TARGET_FILE:lmp_ice>;ICELATTICE_PLUGIN=$<TARGET_FILE:icelatticeplugin>")
  list(APPEND ICE_TESTS python install)    # Debian's python3-lammps: the 2021 library; cmake --install
endif()
# Open MPI's session directory: one base per test, so that two tests that start MPI at the
# same moment (ctest -j2) do not race to create the shared one (Open MPI 4 fails with
# "A call to mkdir was unable to create the desired directory ... File exists")
set(ICE_OMPI_TMP ${CMAKE_CURRENT_BINARY_DIR}/ompi-session)
foreach(t ${ICE_TESTS})
  file(MAKE_DIRECTORY ${ICE_OMPI_TMP}/${t})
  add_test(NAME ${t} COMMAND ${ICE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(${t} PROPERTIES TIMEOUT 600
                       ENVIRONMENT "${_lmp_env};${_mpi_env};OMPI_MCA_orte_tmpdir_base=${ICE_OMPI_TMP}/${t}")
endforeach()
set_tests_properties(mpi PROPERTIES PROCESSORS 2)
set_tests_properties(buoyancy PROPERTIES PROCESSORS 2)
set_tests_properties(contact PROPERTIES PROCESSORS 2)
set_tests_properties(handover PROPERTIES PROCESSORS 2)
set_tests_properties(ridge PROPERTIES PROCESSORS 2)
set_tests_properties(flexure PROPERTIES PROCESSORS 2)
set_tests_properties(3d_invariance PROPERTIES PROCESSORS 2)
set_tests_properties(fragments PROPERTIES PROCESSORS 2)
set_tests_properties(lammps_tools PROPERTIES PROCESSORS 2)

# LAMMPS's own bond-style unit test on ice/brittle and ice/viscoelastic (tests/harness/)
add_subdirectory(harness)

if(ICELATTICE_TEST_LMP)
  return()    # the compile check and the solver test belong to the default build
endif()

# the same sources compile against LAMMPS 4 Feb 2025 (Debian trixie's source package)
add_test(NAME compile_lammps2025
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/compile_lammps2025.sh ${CMAKE_BINARY_DIR}/lammps2025-check)
set_tests_properties(compile_lammps2025 PROPERTIES TIMEOUT 900)

# a throwaway bond law in its own files (tests/newlaw/), built into a test binary beside
# the IceLattice styles: a new law needs no other file (test_newlaw.py)
add_executable(lmp_ice_newlaw newlaw/main_newlaw.cpp newlaw/bond_ice_testlaw.cpp $<TARGET_OBJECTS:icelattice_styles>)
target_link_libraries(lmp_ice_newlaw PRIVATE icelattice_styles ${LAMMPS_LIBRARY})
file(MAKE_DIRECTORY ${ICE_OMPI_TMP}/newlaw)
add_test(NAME newlaw COMMAND ${ICE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_newlaw.py WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(newlaw PROPERTIES TIMEOUT 600 PROCESSORS 2
                     ENVIRONMENT "${_lmp_env};ICE_LMP_NEWLAW=$<TARGET_FILE:lmp_ice_newlaw>;${_mpi_env};OMPI_MCA_orte_tmpdir_base=${ICE_OMPI_TMP}/newlaw")

# the implicit Maxwell-Glen step of ice/viscoelastic, tested directly (GoogleTest)
find_package(GTest REQUIRED)
add_executable(test_glen_solver test_glen_solver.cpp)
target_include_directories(test_glen_solver PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(test_glen_solver PRIVATE GTest::gtest_main)
add_test(NAME glen_solver COMMAND test_glen_solver)
