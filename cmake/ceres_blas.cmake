# Debian's Ceres package brings ATLAS's libf77blas and libatlas: its exported target names them
# beside libblas and liblapack, and its FindSuiteSparse looks for a BLAS with FindBLAS, which
# prefers ATLAS to the generic names. Linked ahead of libblas.so.3, ATLAS then takes CHOLMOD's BLAS
# calls whatever BLAS the system selects with update-alternatives. Found and linked by the generic
# names instead, CHOLMOD, Ceres and featureatlas all get libblas.so.3 and liblapack.so.3: OpenBLAS
# where it is installed (scripts/deps.sh installs it), whose kernels factor large charts faster than
# ATLAS's generic build: whole unwraps of 70k-425k faces 5-14 % faster (bench/RESULTS.md "OpenBLAS";
# solvers/optimize/serial_blas.hpp).
# Use: featureatlas_blas_before_ceres(), find Ceres, featureatlas_blas_after_ceres().
macro(featureatlas_blas_before_ceres)
  if(DEFINED BLA_VENDOR)
    set(featureatlas_saved_bla_vendor "${BLA_VENDOR}")
  endif()
  set(BLA_VENDOR Generic)
endmacro()

macro(featureatlas_blas_after_ceres)
  if(DEFINED featureatlas_saved_bla_vendor)
    set(BLA_VENDOR "${featureatlas_saved_bla_vendor}")
    unset(featureatlas_saved_bla_vendor)
  else()
    unset(BLA_VENDOR)
  endif()
  get_target_property(featureatlas_ceres_links Ceres::ceres INTERFACE_LINK_LIBRARIES)
  if(featureatlas_ceres_links)
    list(FILTER featureatlas_ceres_links EXCLUDE REGEX "lib(f77blas|atlas)\\.(so|a)$")
    set_target_properties(Ceres::ceres PROPERTIES INTERFACE_LINK_LIBRARIES "${featureatlas_ceres_links}")
  endif()
  unset(featureatlas_ceres_links)
endmacro()
