# IceLattice: lattice models of ice failure, as a LAMMPS plugin package.
# SPDX-License-Identifier: GPL-2.0-or-later
#
#   cmake -S . -B build && cmake --build build -j2
#
# Against Debian's LAMMPS (liblammps-dev) the full headers of the installed
# version are fetched once from Debian's source package (Debian ships an
# incomplete set). -DLAMMPS_SOURCE_DIR=/path/to/lammps[/src] uses any other tree;
# -DICELATTICE_PLUGIN_ONLY=ON builds only icelatticeplugin.so (no liblammps
# needed: e.g. a compile check against another LAMMPS version).
cmake_minimum_required(VERSION 3.16)
project(IceLattice VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g -DNDEBUG")

option(ICELATTICE_PLUGIN_ONLY "Build only the plugin (no link against liblammps)" OFF)
set(LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS source tree (or its src/) whose headers to use")
set(ICELATTICE_TEST_LMP "" CACHE FILEPATH
    "Run the test suite with this LAMMPS executable, loading the plugin (with ICELATTICE_PLUGIN_ONLY)")
if(DEFINED ENV{ICELATTICE_CACHE_DIR})
  set(_cache_default "$ENV{ICELATTICE_CACHE_DIR}")
else()
  set(_cache_default "$ENV{HOME}/.cache/icelattice")
endif()
set(ICELATTICE_CACHE_DIR "${_cache_default}" CACHE PATH
    "Where fetched LAMMPS sources are kept")

find_package(MPI REQUIRED COMPONENTS CXX)

if(NOT ICELATTICE_PLUGIN_ONLY)
  find_library(LAMMPS_LIBRARY NAMES lammps REQUIRED)
  message(STATUS "IceLattice: LAMMPS library ${LAMMPS_LIBRARY}")
endif()

# --- the LAMMPS headers -----------------------------------------------------
if(NOT LAMMPS_SOURCE_DIR)
  find_path(LAMMPS_INSTALLED_INCLUDE lammps.h PATH_SUFFIXES lammps)
  if(LAMMPS_INSTALLED_INCLUDE AND EXISTS "${LAMMPS_INSTALLED_INCLUDE}/fmt/format.h"
     AND EXISTS "${LAMMPS_INSTALLED_INCLUDE}/exceptions.h"
     AND EXISTS "${LAMMPS_INSTALLED_INCLUDE}/lammpsplugin.h")
    set(LAMMPS_SOURCE_DIR "${LAMMPS_INSTALLED_INCLUDE}")
  else()
    # Debian's liblammps-dev lacks fmt/ and exceptions.h: take the headers of the
    # exactly matching Debian source package.
    execute_process(COMMAND dpkg-query -W -f=\${source:Version} liblammps-dev
                    OUTPUT_VARIABLE _deb_version RESULT_VARIABLE _rc
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT _rc EQUAL 0 OR NOT _deb_version)
      message(FATAL_ERROR "IceLattice: the installed LAMMPS headers are incomplete and no Debian "
              "package liblammps-dev was found. Pass -DLAMMPS_SOURCE_DIR=/path/to/lammps/src")
    endif()
    execute_process(COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cmake/fetch-lammps-source.sh
                            bookworm "lammps=${_deb_version}" "${ICELATTICE_CACHE_DIR}"
                    OUTPUT_VARIABLE _tree RESULT_VARIABLE _rc OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT _rc EQUAL 0)
      message(FATAL_ERROR "IceLattice: could not fetch the LAMMPS ${_deb_version} source package")
    endif()
    set(LAMMPS_SOURCE_DIR "${_tree}/src")
  endif()
endif()
if(EXISTS "${LAMMPS_SOURCE_DIR}/src/pointers.h")
  set(LAMMPS_SOURCE_DIR "${LAMMPS_SOURCE_DIR}/src")
endif()
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/pointers.h")
  message(FATAL_ERROR "IceLattice: no LAMMPS headers in ${LAMMPS_SOURCE_DIR}")
endif()
file(STRINGS "${LAMMPS_SOURCE_DIR}/version.h" _ver REGEX "LAMMPS_VERSION")
message(STATUS "IceLattice: LAMMPS headers ${LAMMPS_SOURCE_DIR} (${_ver})")

file(READ "${LAMMPS_SOURCE_DIR}/comm.h" _comm_h)
string(FIND "${_comm_h}" "reverse_comm_compute" _pos)
if(NOT _pos EQUAL -1)
  set(ICELATTICE_COMM_2021 ON)
endif()

# --- the styles ---------------------------------------------------------------
# every .cpp in src/ is a style source; glue/ holds the registration, the plugin
# entry and lmp_ice's driver (glue/README.md)
file(GLOB ICELATTICE_STYLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(APPEND ICELATTICE_STYLE_SOURCES glue/icelattice_register.cpp)
add_library(icelattice_styles OBJECT ${ICELATTICE_STYLE_SOURCES})
target_include_directories(icelattice_styles PUBLIC src glue "${LAMMPS_SOURCE_DIR}" "${LAMMPS_SOURCE_DIR}/PLUGIN")
target_compile_definitions(icelattice_styles PUBLIC LAMMPS_SMALLBIG)
if(ICELATTICE_COMM_2021)
  target_compile_definitions(icelattice_styles PUBLIC ICELATTICE_COMM_2021)
endif()
# lmp_ice defines ICELATTICE_POTENTIALS: the installed material sets beside its bin/, or
# those of this source tree (glue/icelattice_register.cpp)
include(GNUInstallDirs)
file(RELATIVE_PATH ICELATTICE_REL_POTENTIALS /p/${CMAKE_INSTALL_BINDIR} /p/${CMAKE_INSTALL_DATADIR}/icelattice/potentials)
set_source_files_properties(glue/icelattice_register.cpp PROPERTIES COMPILE_DEFINITIONS
  "ICELATTICE_REL_POTENTIALS=\"${ICELATTICE_REL_POTENTIALS}\";ICELATTICE_SOURCE_POTENTIALS=\"${CMAKE_CURRENT_SOURCE_DIR}/potentials\"")
target_compile_options(icelattice_styles PRIVATE -Wall -Wextra -Wno-unused-parameter)
# The force loops of ice/brittle and ice/viscoelastic take sqrt, cbrt and pow of
# non-negative values only, so they never set errno there; without the errno
# guard around each call the loops are faster (bench/README.md), with
# bit-identical results.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(src/bond_ice_brittle.cpp src/bond_ice_viscoelastic.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
endif()
target_link_libraries(icelattice_styles PUBLIC MPI::MPI_CXX)
# FFTW3 (fix ice/field): Debian's libfftw3-dev
find_path(FFTW3_INCLUDE_DIR fftw3.h REQUIRED)
find_library(FFTW3_LIBRARY NAMES fftw3 REQUIRED)
target_include_directories(icelattice_styles PUBLIC ${FFTW3_INCLUDE_DIR})
target_link_libraries(icelattice_styles PUBLIC ${FFTW3_LIBRARY})

# plugin for `plugin load` (and the Python registration)
add_library(icelatticeplugin MODULE glue/icelattice_plugin.cpp $<TARGET_OBJECTS:icelattice_styles>)
target_link_libraries(icelatticeplugin PRIVATE icelattice_styles)
set_target_properties(icelatticeplugin PROPERTIES PREFIX "" SUFFIX ".so")

if(NOT ICELATTICE_PLUGIN_ONLY)
  target_link_libraries(icelatticeplugin PRIVATE ${LAMMPS_LIBRARY})
  # keep the styles through `clear` (LAMMPS 29 Sep 2021: Input::clear is
  # destroy + create + post_create; see glue/main_clear.cpp)
  set(_clear_src "")
  if(ICELATTICE_COMM_2021)
    set(_clear_src glue/main_clear.cpp)
  endif()
  add_executable(lmp_ice glue/main.cpp ${_clear_src} $<TARGET_OBJECTS:icelattice_styles>)
  target_link_libraries(lmp_ice PRIVATE icelattice_styles ${LAMMPS_LIBRARY})

  enable_testing()
  add_subdirectory(tests)

  # cmake --install build [--prefix P]: lmp_ice, the plugin, and the Python module with
  # the plugin beside it (icelattice.register() finds it there), for Debian's python3
  set(ICELATTICE_PYTHON_DIR "lib/python3/dist-packages" CACHE STRING "Python module folder (under the prefix)")
  install(TARGETS lmp_ice RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(TARGETS icelatticeplugin LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/icelattice)
  install(FILES python/icelattice.py DESTINATION ${ICELATTICE_PYTHON_DIR})
  install(TARGETS icelatticeplugin LIBRARY DESTINATION ${ICELATTICE_PYTHON_DIR})
  # the material sets (decks read them with include ${ICELATTICE_POTENTIALS}/<set>) and the
  # documentation
  install(DIRECTORY potentials/ DESTINATION ${CMAKE_INSTALL_DATADIR}/icelattice/potentials)
  install(DIRECTORY doc/ DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/icelattice)
  install(FILES README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/icelattice)
elseif(ICELATTICE_TEST_LMP)
  enable_testing()
  add_subdirectory(tests)
endif()
