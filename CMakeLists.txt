# railode: an electric railway vehicle (ODE rigid bodies) with a flexible ANCF catenary
# and wheel-rail contact.  Three libraries and their programs:
#   ancf      (ancf/)    planar ANCF wires, solvers, catenary builder   needs CHOLMOD, libm
#   wrcontact (contact/) wheel-rail profiles, contact, creep, track      needs GSL, libm
#   railode   (plugin/)  the ODE glue                                    needs ODE, libccd,
#                                                                        liquid-dsp + the two above
# ODE is looked for only when the plugin is built (RAILODE_BUILD_PLUGIN, default ON): the two
# libraries and their programs and tests configure without it.
cmake_minimum_required(VERSION 3.16)
project(railode VERSION 0.1.0 LANGUAGES C)

option(RAILODE_BUILD_TESTS "Build the CTest suite in tests/" ON)
option(RAILODE_BUILD_DEMOS "Build the programs in demos/" ON)
option(RAILODE_BUILD_PLUGIN "Build the ODE glue in plugin/ (needs ODE, double precision)" ON)
option(RAILODE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RAILODE_WERROR "Treat compiler warnings as errors" OFF)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Warnings on and clean; reproducible floating point (no FMA contraction, never -ffast-math).
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
if(RAILODE_WERROR)
  add_compile_options(-Werror)
endif()
if(RAILODE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# POSIX/XSI for clock_gettime, getrusage, strdup and M_PI; the code stays C11 otherwise.
add_compile_definitions(_XOPEN_SOURCE=700)

# Finds the external libraries.  Every "not found" names the Debian package to install.
find_package(PkgConfig)
if(NOT PKG_CONFIG_FOUND)
  message(FATAL_ERROR "pkg-config not found: install it with  apt-get install pkg-config")
endif()

# libm
find_library(RAILODE_LIBM m)
if(NOT RAILODE_LIBM)
  set(RAILODE_LIBM "")
endif()

# ODE, double precision only: our API passes doubles straight into dReal.  Only the plugin
# needs it.
if(RAILODE_BUILD_PLUGIN)
  pkg_check_modules(ODE IMPORTED_TARGET ode)
  if(NOT ODE_FOUND)
    message(FATAL_ERROR "ODE not found by pkg-config: install it with  apt-get install libode-dev"
                        "  (or configure with -DRAILODE_BUILD_PLUGIN=OFF to build ancf and "
                        "contact only)")
  endif()
  pkg_get_variable(ODE_PRECISION ode precision)
  if(NOT ODE_PRECISION STREQUAL "dDOUBLE")
    message(FATAL_ERROR "ODE is built with precision '${ODE_PRECISION}', railode needs dDOUBLE "
                        "(Debian's libode-dev is double precision: apt-get install libode-dev)")
  endif()
  # libccd: the convex query between the collector strip and the contact wire (double
  # precision, as Debian builds it).
  pkg_check_modules(CCD IMPORTED_TARGET ccd)
  if(NOT CCD_FOUND)
    message(FATAL_ERROR "libccd not found by pkg-config: install it with  apt-get install libccd-dev")
  endif()
  # liquid-dsp: the Butterworth low-pass of the EN 50318 statistics.  Debian ships no
  # pkg-config file for it.
  find_path(LIQUID_INCLUDE_DIR liquid/liquid.h)
  find_library(LIQUID_LIBRARY liquid)
  if(NOT LIQUID_INCLUDE_DIR OR NOT LIQUID_LIBRARY)
    message(FATAL_ERROR "liquid-dsp not found: install it with  apt-get install libliquid-dev")
  endif()
  add_library(railode_liquid INTERFACE)
  target_include_directories(railode_liquid INTERFACE ${LIQUID_INCLUDE_DIR})
  target_link_libraries(railode_liquid INTERFACE ${LIQUID_LIBRARY})
endif()

# CHOLMOD: Debian ships no pkg-config or CMake file for it.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY cholmod)
if(NOT CHOLMOD_INCLUDE_DIR OR NOT CHOLMOD_LIBRARY)
  message(FATAL_ERROR "CHOLMOD (SuiteSparse) not found: install it with  apt-get install libsuitesparse-dev")
endif()
add_library(railode_cholmod INTERFACE)
target_include_directories(railode_cholmod INTERFACE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(railode_cholmod INTERFACE ${CHOLMOD_LIBRARY})

# GSL: splines and elliptic integrals of the contact library.
pkg_check_modules(GSL IMPORTED_TARGET gsl)
if(NOT GSL_FOUND)
  message(FATAL_ERROR "GSL not found by pkg-config: install it with  apt-get install libgsl-dev")
endif()

# inih and cJSON: the scenario files and the run metadata of the programs in demos/ only.
if(RAILODE_BUILD_DEMOS)
  pkg_check_modules(INIH IMPORTED_TARGET inih)
  if(NOT INIH_FOUND)
    message(FATAL_ERROR "inih not found by pkg-config: install it with  apt-get install libinih-dev")
  endif()
  pkg_check_modules(CJSON IMPORTED_TARGET libcjson)
  if(NOT CJSON_FOUND)
    message(FATAL_ERROR "cJSON not found by pkg-config: install it with  apt-get install libcjson-dev")
  endif()
endif()

# Installation (cmake --install build [--prefix DIR]): the three libraries, their public
# headers in include/railode/, a CMake package (find_package(railode CONFIG): railode::railode,
# railode::ancf, railode::wrcontact) and railode.pc, in the GNUInstallDirs places.
# The libraries are static [choice]: their definition structs change from version to version
# (0.x promises no ABI), so a program holds the code its headers were compiled for; no
# internal function (ancf_*, wr_*, ro_* helpers) becomes an exported symbol; and a program
# linked against a prefix of its own runs without an RPATH or LD_LIBRARY_PATH.  The price:
# a program links their dependencies itself, which the CMake package does by itself and
# pkg-config does with --static.  -DCMAKE_POSITION_INDEPENDENT_CODE=ON builds them to be
# linked into a shared object (a simulator's plugin).
include(GNUInstallDirs)
set(RAILODE_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/railode)
set(RAILODE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/railode)
# libm: the found file in the build tree, by name once installed
set(RAILODE_INSTALL_LIBM "")
if(RAILODE_LIBM)
  set(RAILODE_INSTALL_LIBM $<INSTALL_INTERFACE:m>)
endif()

add_subdirectory(ancf)
add_subdirectory(contact)
if(RAILODE_BUILD_PLUGIN)
  add_subdirectory(plugin)
endif()
# the package files (cmake/railode_package.cmake)
include(cmake/railode_package.cmake)
if(RAILODE_BUILD_DEMOS)
  add_subdirectory(demos)
endif()
if(RAILODE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
