cmake_minimum_required(VERSION 3.20)
project(Kerf VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(KERF_NATIVE "Tune for this machine's CPU (-march=native); off keeps binaries portable" OFF)
option(KERF_BUILD_TESTS "Build unit tests and register regression cases" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(KerfRequire)

# --- Dependencies (why each is here: README.md, "Dependencies") ---
find_package(MPI COMPONENTS C CXX QUIET)
kerf_require("MPI" "libopenmpi-dev" MPI_FOUND)

find_package(Trilinos QUIET COMPONENTS Teuchos Tpetra Zoltan2 NOX Thyra Stratimikos Belos Ifpack2 MueLu)
kerf_require("Trilinos (Teuchos, Tpetra, Zoltan2, NOX, Thyra, Stratimikos, Belos, Ifpack2, MueLu)"
             "trilinos-all-dev libptscotch-dev libscotch-dev" Trilinos_FOUND)
add_library(Kerf::Trilinos INTERFACE IMPORTED)
set_target_properties(Kerf::Trilinos PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "${Trilinos_INCLUDE_DIRS};${Trilinos_TPL_INCLUDE_DIRS}"
  INTERFACE_LINK_LIBRARIES "${Trilinos_LIBRARIES}")

find_package(ExodusII QUIET)
kerf_require("the Exodus II library" "libexodusii-dev libnetcdf-dev" ExodusII_FOUND)

# netCDF directly: checkpoint files (Exodus is built on it, so it is there wherever Exodus is).
find_path(NETCDF_INCLUDE_DIR netcdf.h)
find_library(NETCDF_LIBRARY netcdf)
set(NETCDF_FOUND FALSE)
if(NETCDF_INCLUDE_DIR AND NETCDF_LIBRARY)
  set(NETCDF_FOUND TRUE)
endif()
kerf_require("netCDF (checkpoint files)" "libnetcdf-dev" NETCDF_FOUND)

find_path(MUPARSER_INCLUDE_DIR muParser.h)
find_library(MUPARSER_LIBRARY muparser)
set(MUPARSER_FOUND FALSE)
if(MUPARSER_INCLUDE_DIR AND MUPARSER_LIBRARY)
  set(MUPARSER_FOUND TRUE)
endif()
kerf_require("muparser (expressions in boundary conditions)" "libmuparser-dev" MUPARSER_FOUND)

find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp)
set(NANOFLANN_FOUND FALSE)
if(NANOFLANN_INCLUDE_DIR)
  set(NANOFLANN_FOUND TRUE)
endif()
kerf_require("nanoflann (k-d tree neighbor search)" "libnanoflann-dev" NANOFLANN_FOUND)

find_package(Eigen3 QUIET NO_MODULE)
kerf_require("Eigen 3 (small dense linear algebra)" "libeigen3-dev" Eigen3_FOUND)

find_package(Boost QUIET)
kerf_require("Boost" "libboost-dev" Boost_FOUND)

# --- Compiler flags: portable by default ---
if(KERF_NATIVE)
  add_compile_options(-march=native)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-missing-field-initializers)

# --- The Kerf library: core, discretization, bc, io, solvers, and every model plugin ---
# Model plugins are found by glob so that a new model is new files only; they go into an OBJECT
# library so their self-registration objects are always linked (no static-library dropping).
file(GLOB_RECURSE KERF_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/core/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/discretization/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/bc/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/solvers/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/app/simulation.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/materials/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/damage/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/contact/*.cpp)
add_library(kerf_lib OBJECT ${KERF_SOURCES})
target_include_directories(kerf_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}
  ${MUPARSER_INCLUDE_DIR} ${NANOFLANN_INCLUDE_DIR} ${NETCDF_INCLUDE_DIR})
target_link_libraries(kerf_lib PUBLIC Kerf::Trilinos Kerf::ExodusII MPI::MPI_CXX Eigen3::Eigen
  Boost::headers ${MUPARSER_LIBRARY} ${NETCDF_LIBRARY})
target_compile_definitions(kerf_lib PUBLIC KERF_VERSION="${PROJECT_VERSION}")

add_executable(kerf src/app/main.cpp)
target_link_libraries(kerf PRIVATE kerf_lib)

if(KERF_BUILD_TESTS)
  enable_testing()
endif()
add_subdirectory(regression)
if(KERF_BUILD_TESTS)
  add_subdirectory(tests)
endif()
