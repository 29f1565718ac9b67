# The libtorch peer (codelevel_libtorch_peer), built only when libtorch is installed (Debian
# libtorch-dev; scripts/install-peers.sh). The main build never requires it.
find_package(Torch QUIET PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/Torch
             /usr/lib/x86_64-linux-gnu/cmake/Torch)
if(Torch_FOUND)
  message(STATUS "libtorch ${Torch_VERSION} found: building bench/peers/codelevel_libtorch_peer")
  add_executable(codelevel_libtorch_peer libtorch_peer.cpp)
  target_link_libraries(codelevel_libtorch_peer PRIVATE ${TORCH_LIBRARIES})
  # libtorch 1.13's headers: unused parameters and deprecated copies under GCC 12 and C++20.
  target_compile_options(codelevel_libtorch_peer PRIVATE -Wno-unused-parameter -Wno-deprecated
                         -Wno-deprecated-copy -Wno-redundant-move)
else()
  message(STATUS "libtorch not found: the libtorch peer is not built (scripts/install-peers.sh)")
endif()
