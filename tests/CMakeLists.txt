# IceLattice test suite: `ctest --test-dir build`. The tests are Python scripts run by
# Debian's /usr/bin/python3 (it sees python3-lammps, numpy and matplotlib).
find_program(ICE_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT ICE_PYTHON)
  find_program(ICE_PYTHON NAMES python3 REQUIRED)
endif()

set(ICE_TESTS uniaxial energy break cracks restart mpi bad_input python viscoelastic viscoelastic_lattice clear energy_balance indenter indentation)
foreach(t ${ICE_TESTS})
  add_test(NAME ${t} COMMAND ${ICE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(${t} PROPERTIES TIMEOUT 600 ENVIRONMENT
    "ICE_LMP=$<TARGET_FILE:lmp_ice>;ICELATTICE_PLUGIN=$<TARGET_FILE:icelatticeplugin>;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endforeach()
set_tests_properties(mpi PROPERTIES PROCESSORS 2)

# the same sources compile against LAMMPS 4 Feb 2025 (Debian trixie's source package)
add_test(NAME compile_lammps2025
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/compile_lammps2025.sh ${CMAKE_BINARY_DIR}/lammps2025-check)
set_tests_properties(compile_lammps2025 PROPERTIES TIMEOUT 900)

# the implicit Maxwell-Glen step of ice/viscoelastic, tested directly (GoogleTest)
find_package(GTest REQUIRED)
add_executable(test_glen_solver test_glen_solver.cpp)
target_include_directories(test_glen_solver PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(test_glen_solver PRIVATE GTest::gtest_main)
add_test(NAME glen_solver COMMAND test_glen_solver)
