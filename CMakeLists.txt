cmake_minimum_required(VERSION 3.25)
project(iwdsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# Build switches (README, Development). The configure presets turn IWDSIM_WERROR on.
option(IWDSIM_WERROR "Treat warnings as errors" OFF)
option(IWDSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(IWDSIM_BENCH "Build benchmarks" ON)
option(IWDSIM_WINDOW "Build the real-time simulator's window (iwdsim drive; SDL2, OpenGL)" ON)
option(IWDSIM_BROWSER_TEST
  "Build and register the report's browser test (tests/report/*_browser.cpp; needs Chromium)" ON)
option(IWDSIM_WINDOW
  "Build the real-time front end's parts that need SDL2: src/input, iwdsim devices, tests/input" ON)
option(IWDSIM_MPI "Campaigns across machines with mpirun (OpenMPI; docs/campaigns.md)" ON)
option(IWDSIM_FUZZ
  "Build the loaders' libFuzzer targets in fuzz/ instead of the tests (clang; docs/fuzzing.md)" OFF)

# Rebuilds of unchanged sources come from ccache when it is installed (it is optional).
option(IWDSIM_CCACHE "Compile through ccache when it is found" ON)
if(IWDSIM_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(IWDSIM_CCACHE_PROGRAM ccache)
  if(IWDSIM_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER "${IWDSIM_CCACHE_PROGRAM}")
  endif()
endif()

add_library(iwdsim_warnings INTERFACE)
target_compile_options(iwdsim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion $<$<BOOL:${IWDSIM_WERROR}>:-Werror>
  # GCC 12 reports false -Wrestrict on std::string concatenation at -O3 (GCC bug 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
  # ... and, under AddressSanitizer at -O2, false -Wmaybe-uninitialized inside libstdc++'s
  # std::function as std::regex uses it.
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<BOOL:${IWDSIM_SANITIZE}>>:-Wno-maybe-uninitialized>)
if(IWDSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(IWDSIM_FUZZ)
  # Coverage for libFuzzer in every library; the fuzz targets add libFuzzer's main (fuzz/).
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "IWDSIM_FUZZ needs clang (libFuzzer): cmake --preset fuzz")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(SUNDIALS REQUIRED COMPONENTS arkode nvecserial)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(pugixml REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PROJ REQUIRED IMPORTED_TARGET proj)  # GPS tracks, OpenDRIVE geoReference
find_package(OpenSSL REQUIRED)  # SHA-256 of the result manifest (EVP)
find_package(Boost REQUIRED)  # header-only: Student's t quantiles (Boost.Math) of campaigns
if(IWDSIM_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only, from C++
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()
if(IWDSIM_WINDOW)
  find_package(SDL2 REQUIRED CONFIG)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
endif()

include(cmake/iwdsim.cmake)
add_subdirectory(src)

include(CTest)
if(IWDSIM_FUZZ)
  add_subdirectory(fuzz)  # its ctest runs are the only tests of a fuzz build
elseif(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(IWDSIM_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# The Python module `iwdsim` (python/, docs/python.md), for the system interpreter, whose NumPy
# Debian ships. Never in a sanitised or fuzz build: an ASan extension needs the runtime preloaded
# into an interpreter that was not built with it.
if(NOT IWDSIM_SANITIZE AND NOT IWDSIM_FUZZ)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python COMPONENTS Interpreter Development.Module QUIET)
  set(PYBIND11_FINDPYTHON ON)
  if(Python_FOUND)
    find_package(pybind11 CONFIG QUIET)
  endif()
endif()
option(IWDSIM_PYTHON "Build the Python module iwdsim (pybind11; docs/python.md)" ${pybind11_FOUND})
if(IWDSIM_PYTHON AND (IWDSIM_SANITIZE OR IWDSIM_FUZZ))
  message(STATUS "IWDSIM_PYTHON is off in a sanitised or fuzz build (docs/python.md)")
  set(IWDSIM_PYTHON OFF)
endif()
if(IWDSIM_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "IWDSIM_PYTHON needs pybind11 and Python (python3-pybind11, python3-dev)")
  endif()
  add_subdirectory(python)
endif()
