cmake_minimum_required(VERSION 3.20)
project(stiffx VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(STIFFX_WERROR "Treat warnings as errors" OFF)
option(STIFFX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STIFFX_BUILD_TESTS "Build the GoogleTest suite" ON)
option(STIFFX_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(STIFFX_FUZZ "Build only the libFuzzer targets in fuzz/ (clang; preset fuzz)" OFF)

# ccache, when installed, makes rebuilds in several build trees (release, asan, worktrees) cheap.
find_program(STIFFX_CCACHE ccache)
if(STIFFX_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${STIFFX_CCACHE})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(StiffxDeps)
include(StiffxWarnings)
include(StiffxVersion)

# Every module includes headers as "module/file.hpp" from the project root.
set(STIFFX_ROOT ${CMAKE_CURRENT_SOURCE_DIR})

# The fuzz build (scripts/fuzz.sh): core, fem and the fuzz targets only, all instrumented.
if(STIFFX_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

# The Python module (python/, `import stiffx`) is built when pybind11 is found (Debian's
# pybind11-dev and python3-pybind11, scripts/setup.sh). Its libraries are linked into a shared
# object, so every static library is then compiled position-independent.
option(STIFFX_PYTHON "Build the Python module stiffx when pybind11 is found" ON)
# Not under the sanitizers: an ASan-instrumented module cannot be imported into an uninstrumented
# interpreter (the ASan runtime must be loaded first), so the asan preset leaves it out.
if(STIFFX_PYTHON AND NOT STIFFX_SANITIZE)
  # Debian's interpreter: numpy, scipy, pytest and pybind11 are Debian's packages for it, not for
  # another python3 that may come first on PATH (pyenv).
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3 COMPONENTS Interpreter Development.Module QUIET)
  if(Python_FOUND)
    find_package(pybind11 CONFIG QUIET)
  endif()
  if(pybind11_FOUND)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  else()
    message(STATUS "pybind11 not found: the Python module stiffx is not built")
  endif()
endif()

# Modules in dependency order. fem/ and analytic/ depend on core/ only; they meet in crossval/.
foreach(module core fem meshes analytic crossval)
  add_subdirectory(${module})
endforeach()
if(pybind11_FOUND)
  add_subdirectory(python)
endif()

if(STIFFX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(STIFFX_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
