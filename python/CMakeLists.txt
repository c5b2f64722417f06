# The Python module `asip` (pybind11) and its pytest suite, built when python3 with its
# development files, numpy and pybind11 are found (scripts/install-deps installs them). The
# module goes to build/python/, which the tests put on PYTHONPATH.
# Debian's python3, for which scripts/install-deps installs numpy, pytest and matplotlib, unless
# -DPython3_EXECUTABLE names another: a python3 found first on PATH (pyenv's, say) lacks them.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE numpy_missing
                  OUTPUT_QUIET ERROR_QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND OR numpy_missing)
  message(STATUS "python: not built (needs python3-dev, python3-numpy and pybind11-dev)")
  return()
endif()

file(GLOB py_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(asip_python MODULE NO_EXTRAS ${py_srcs})
target_compile_options(asip_python PRIVATE ${ASIP_WARNINGS})
target_link_libraries(asip_python PRIVATE asip_eval asip_config)
set_target_properties(asip_python PROPERTIES OUTPUT_NAME asip
                                             LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)

# python3 -m pytest python/tests, with the module and the program it compares against.
if(ASIP_BUILD_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE pytest_missing
                  OUTPUT_QUIET ERROR_QUIET)
  if(pytest_missing)
    message(STATUS "python: tests not registered (needs python3-pytest)")
  else()
    # No __pycache__ folders in the source tree.
    set(py_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "MPLBACKEND=Agg" "PYTHONDONTWRITEBYTECODE=1")
    if(ASIP_BUILD_APP)
      list(APPEND py_env "ASIP_BIN=$<TARGET_FILE:asip>")
    endif()
    add_test(NAME python_pytest
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/tests
             WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    set_tests_properties(python_pytest PROPERTIES ENVIRONMENT "${py_env}" TIMEOUT 600)
  endif()
endif()
