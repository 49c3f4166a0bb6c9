# The Python module `featureatlas` (pybind11), built when pybind11 is found (Debian: pybind11-dev),
# and its pytest suite (python3-numpy, python3-pytest) run by ctest.
#
# Debian's numpy and pytest belong to the system interpreter, /usr/bin/python3; a pyenv or venv
# python earlier on PATH would lack them, so that one is the default. Pass -DPython_EXECUTABLE=...
# to build for another interpreter (of the same Python version as its numpy).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3 COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT pybind11_FOUND)
  message(STATUS "featureatlas: pybind11 or Python's development files not found; no Python module")
  return()
endif()

pybind11_add_module(featureatlas_python featureatlas_module.cpp stages.cpp arrays.cpp)
set_target_properties(featureatlas_python PROPERTIES OUTPUT_NAME featureatlas)
target_link_libraries(featureatlas_python PRIVATE featureatlas::featureatlas)

# Installed into the interpreter's site directory under the prefix, e.g.
# /usr/local/lib/python3.11/dist-packages for `--prefix /usr/local` on Debian; an absolute
# FEATUREATLAS_PYTHON_INSTALL_DIR (say `python3 -m site --user-site`) puts it anywhere.
execute_process(COMMAND "${Python_EXECUTABLE}" -c
                "import sysconfig; print('lib/' + sysconfig.get_path('platlib').split('/lib/', 1)[1])"
                OUTPUT_VARIABLE site_dir OUTPUT_STRIP_TRAILING_WHITESPACE)
set(FEATUREATLAS_PYTHON_INSTALL_DIR "${site_dir}" CACHE STRING
    "where `cmake --install` puts the Python module (relative to the prefix, or absolute)")
install(TARGETS featureatlas_python LIBRARY DESTINATION "${FEATUREATLAS_PYTHON_INSTALL_DIR}")

if(FEATUREATLAS_BUILD_TESTS)
  execute_process(COMMAND "${Python_EXECUTABLE}" -c "import numpy, pytest" RESULT_VARIABLE missing
                  OUTPUT_QUIET ERROR_QUIET)
  if(missing)
    message(STATUS "featureatlas: ${Python_EXECUTABLE} has no numpy or pytest; the Python tests are not run")
  else()
    add_test(NAME python_bindings
             COMMAND "${Python_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/tests")
    set_tests_properties(python_bindings PROPERTIES TIMEOUT 600 ENVIRONMENT
      "PYTHONPATH=$<TARGET_FILE_DIR:featureatlas_python>;FEATUREATLAS_CLI=$<TARGET_FILE:featureatlas>;FEATUREATLAS_DATA_DIR=${FEATUREATLAS_DATA_DIR}")
  endif()
endif()
