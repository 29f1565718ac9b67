cmake_minimum_required(VERSION 3.25)
project(codelevel VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

# -march=native makes Eigen use AVX-512/FMA. Results are bit-identical run to run on one build and
# machine; a build without it (OFF) computes slightly different floating-point values.
option(CODELEVEL_NATIVE "Compile with -march=native" ON)
# A portable target instead (e.g. -DCODELEVEL_TARGET=x86-64-v3: AVX2/FMA, no AVX-512), for
# cluster nodes older than the build machine, where a -march=native binary can die with an illegal
# instruction. It is part of the numerics version (its flags and instruction set), so its runs
# never mix with a native build's. Empty (the default) leaves CODELEVEL_NATIVE in charge.
set(CODELEVEL_TARGET "" CACHE STRING "-march target instead of native, e.g. x86-64-v3")
if(CODELEVEL_TARGET)
  if(NOT CODELEVEL_TARGET MATCHES "^[A-Za-z0-9_.-]+$")
    message(FATAL_ERROR "CODELEVEL_TARGET '${CODELEVEL_TARGET}' is not a -march name")
  endif()
  add_compile_options(-march=${CODELEVEL_TARGET})
elseif(CODELEVEL_NATIVE)
  add_compile_options(-march=native)
endif()
add_compile_options(-Wall -Wextra)
# GCC 12 reports Eigen's AVX-512 float reductions as "may be used uninitialized" (a false
# positive inside avx512fintrin.h's undefined-vector idiom).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-maybe-uninitialized)
  # GCC before 14 also reports designated initializers that leave members to their default
  # member initializers (report/document.h's nodes are built that way) as missing.
  if(CMAKE_CXX_COMPILER_VERSION VERSION_LESS 14)
    add_compile_options(-Wno-missing-field-initializers)
  endif()
  # GCC 12 (bookworm's) at -O3 reports std::string concatenation inside libstdc++ as an
  # exabyte-sized overlapping memcpy (GCC bug 105329 and its kin: false positives).
  add_compile_options(-Wno-restrict -Wno-stringop-overflow -Wno-array-bounds)
endif()

# Scalar of the policy/value networks, losses, advantages and optimizers (algos/real.h). float32
# is the default, as in the paper's PyTorch code, and about 2x faster per update than float64;
# running statistics and everything the environments compute stay double either way. The
# precision is part of the code version, so results of the two builds never mix in a store.
set(CODELEVEL_PRECISION "float32" CACHE STRING "Network scalar type: float32 or float64")
set_property(CACHE CODELEVEL_PRECISION PROPERTY STRINGS float32 float64)
if(CODELEVEL_PRECISION STREQUAL "float64")
  add_compile_definitions(CODELEVEL_REAL_FLOAT64=1)
elseif(NOT CODELEVEL_PRECISION STREQUAL "float32")
  message(FATAL_ERROR "CODELEVEL_PRECISION must be float32 or float64, not '${CODELEVEL_PRECISION}'")
endif()

# Coverage-guided fuzz targets of the parsers of outside input (tests/fuzz), built with clang's
# libFuzzer in a build directory of their own; every library is instrumented and sanitized then.
option(CODELEVEL_FUZZ "Build the libFuzzer targets fuzz_* (clang only)" OFF)
if(CODELEVEL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CODELEVEL_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(mujoco 2.2 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(fmt REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

# Data files (MJCF models, presets, studies, paper numbers) are found through this directory.
set(CODELEVEL_DATA_DIR ${CMAKE_SOURCE_DIR})

add_subdirectory(common)
add_subdirectory(envs)
add_subdirectory(algos)
add_subdirectory(stats)
add_subdirectory(results)
add_subdirectory(harness)
add_subdirectory(report)
add_subdirectory(apps)
add_subdirectory(bench)

# Precompiled standard, fmt and GoogleTest headers for the targets whose code cannot move a bit
# (stats, results, harness, report, apps, the tests): 13% off a fresh build on 2 cores
# (BENCHMARKS.md). algos/ and envs/, which decide the numbers, compile without them, so the
# numerics version (cmake/numerics_version.cmake) and every stored run are untouched.
option(CODELEVEL_PCH "Precompile common headers for the non-numerics targets" ON)
set(CODELEVEL_PCH_HEADERS <algorithm> <cmath> <cstdint> <filesystem> <fstream> <map> <optional>
    <set> <sstream> <string> <vector> <fmt/format.h> <toml++/toml.h>)
function(codelevel_precompile target)
  if(CODELEVEL_PCH)
    target_precompile_headers(${target} PRIVATE ${CODELEVEL_PCH_HEADERS} ${ARGN})
  endif()
endfunction()
foreach(_t codelevel_stats codelevel_results codelevel_harness codelevel_report codelevel)
  codelevel_precompile(${_t})
endforeach()

enable_testing()
include(GoogleTest)
add_subdirectory(tests)
if(CODELEVEL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
