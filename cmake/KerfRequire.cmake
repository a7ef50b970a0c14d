# kerf_require(<what> <debian-package> <found-var>): stop with a message naming the package to install.
function(kerf_require what package found)
  if(NOT ${found})
    message(FATAL_ERROR "Kerf needs ${what}: install the Debian package '${package}' "
                        "(scripts/setup.sh installs every dependency).")
  endif()
endfunction()
