# Finds the Exodus II library: SEACAS's (from a Trilinos built with SEACAS) when present,
# else Debian's standalone libexodusii-dev. Defines the imported target Kerf::ExodusII.
#
# Debian 12's Trilinos has no SEACAS, so the standalone library is the usual hit there.
include(FindPackageHandleStandardArgs)

if(TARGET Kerf::ExodusII)
  set(ExodusII_FOUND TRUE)
  return()
endif()

set(_exo_seacas_target "")
if(DEFINED Trilinos_LIBRARIES)
  foreach(_t exodus SEACASExodus::all_libs SEACASExodus_exodus)
    if(TARGET ${_t})
      set(_exo_seacas_target ${_t})
      break()
    endif()
  endforeach()
endif()

if(_exo_seacas_target)
  add_library(Kerf::ExodusII INTERFACE IMPORTED)
  set_target_properties(Kerf::ExodusII PROPERTIES INTERFACE_LINK_LIBRARIES ${_exo_seacas_target})
  set(ExodusII_FOUND TRUE)
  message(STATUS "Exodus II: SEACAS target ${_exo_seacas_target} from Trilinos")
  return()
endif()

find_path(ExodusII_INCLUDE_DIR exodusII.h PATH_SUFFIXES exodusii)
find_library(ExodusII_LIBRARY NAMES exoIIv2c exodus)
find_library(ExodusII_NETCDF_LIBRARY NAMES netcdf)
find_package_handle_standard_args(ExodusII
  REQUIRED_VARS ExodusII_LIBRARY ExodusII_INCLUDE_DIR ExodusII_NETCDF_LIBRARY
  FAIL_MESSAGE "Exodus II not found: install Debian's libexodusii-dev and libnetcdf-dev (scripts/setup.sh does), or use a Trilinos built with SEACAS")
if(ExodusII_FOUND)
  add_library(Kerf::ExodusII INTERFACE IMPORTED)
  set_target_properties(Kerf::ExodusII PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${ExodusII_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${ExodusII_LIBRARY};${ExodusII_NETCDF_LIBRARY}")
endif()
