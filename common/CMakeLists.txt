file(GLOB CODELEVEL_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# The code version stored beside every result: the git commit at build time (regenerated on every
# build; the file changes only when the commit does), suffixed with the network precision.
set(CODELEVEL_VERSION_CPP ${CMAKE_CURRENT_BINARY_DIR}/code_version.cpp)
add_custom_target(codelevel_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${CODELEVEL_VERSION_CPP}
          -DPRECISION=${CODELEVEL_PRECISION}
          -P ${CMAKE_SOURCE_DIR}/cmake/code_version.cmake
  BYPRODUCTS ${CODELEVEL_VERSION_CPP}
  COMMENT "code version")

# The numerics version (cmake/numerics_version.cmake): a hash of the sources, models and presets
# that decide the numbers plus the build parameters below, computed once at configure time.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)
get_directory_property(_global_opts DIRECTORY ${CMAKE_SOURCE_DIR} COMPILE_OPTIONS)
set(_flags ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bt}} ${_global_opts})
string(REPLACE " " ";" _flags "${_flags}")
list(FILTER _flags EXCLUDE REGEX "^-W|^$")  # warnings do not change code
string(JOIN " " CODELEVEL_NUMERICS_FLAGS ${_flags})
set(CODELEVEL_NUMERICS_COMPILER "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
set(CODELEVEL_NUMERICS_TARGET "portable")
set(CODELEVEL_NUMERICS_ARCH "portable")
# The -march the build compiles for: CODELEVEL_TARGET (CMakeLists.txt) or native.
set(_march "")
if(CODELEVEL_TARGET)
  set(_march ${CODELEVEL_TARGET})
elseif(CODELEVEL_NATIVE)
  set(_march native)
endif()
if(_march)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -march=${_march} -dM -E -x c++ /dev/null
                  OUTPUT_VARIABLE _macros ERROR_QUIET)
  string(REGEX MATCHALL "#define __[A-Z0-9_]+__ 1" _defs "${_macros}")
  list(FILTER _defs INCLUDE REGEX
       "__(MMX|SSE|AVX|FMA|F16C|BMI|LZCNT|POPCNT|VPCLMULQDQ|GFNI|VAES|AES|PCLMUL|SHA|ADX|AMX)")
  list(SORT _defs)
  string(REGEX REPLACE "#define __([A-Z0-9_]+)__ 1" "\\1" _isa "${_defs}")
  string(JOIN "," CODELEVEL_NUMERICS_TARGET ${_isa})
  if(_march STREQUAL "native")
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -march=native -Q --help=target
                    OUTPUT_VARIABLE _target ERROR_QUIET)
    string(REGEX MATCH "-march=[ \t]+([A-Za-z0-9_.-]+)" _m "${_target}")
    set(CODELEVEL_NUMERICS_ARCH "native (${CMAKE_MATCH_1})")
  else()
    set(CODELEVEL_NUMERICS_ARCH "${_march}")
  endif()
endif()
set(CODELEVEL_NUMERICS_ARGS -DSRC=${CMAKE_SOURCE_DIR} -DPRECISION=${CODELEVEL_PRECISION}
    "-DCOMPILER=${CODELEVEL_NUMERICS_COMPILER}" "-DFLAGS=${CODELEVEL_NUMERICS_FLAGS}"
    "-DTARGET=${CODELEVEL_NUMERICS_TARGET}" "-DARCH=${CODELEVEL_NUMERICS_ARCH}" -DEIGEN=${Eigen3_VERSION} -DMUJOCO=${mujoco_VERSION})
set(CODELEVEL_NUMERICS_ARGS ${CODELEVEL_NUMERICS_ARGS} PARENT_SCOPE)
set(CODELEVEL_NUMERICS_CPP ${CMAKE_CURRENT_BINARY_DIR}/raw_numerics_version.cpp)
add_custom_target(codelevel_numerics_version
  COMMAND ${CMAKE_COMMAND} ${CODELEVEL_NUMERICS_ARGS} -DOUT=${CODELEVEL_NUMERICS_CPP}
          -P ${CMAKE_SOURCE_DIR}/cmake/numerics_version.cmake
  BYPRODUCTS ${CODELEVEL_NUMERICS_CPP}
  COMMENT "numerics version" VERBATIM)

add_library(codelevel_common STATIC ${CODELEVEL_COMMON_SOURCES} ${CODELEVEL_VERSION_CPP}
            ${CODELEVEL_NUMERICS_CPP})
add_dependencies(codelevel_common codelevel_version codelevel_numerics_version)
target_include_directories(codelevel_common PUBLIC ${CMAKE_SOURCE_DIR})
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/data_path.cpp PROPERTIES
  COMPILE_DEFINITIONS "CODELEVEL_DATA_DIR=\"${CODELEVEL_DATA_DIR}\"")
target_link_libraries(codelevel_common PUBLIC fmt::fmt tomlplusplus::tomlplusplus)
# The arguments above, one per line, for tests/common/numerics_version_test.cpp.
string(JOIN "\n" _args_text ${CODELEVEL_NUMERICS_ARGS})
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/numerics_version_args.txt "${_args_text}\n")
