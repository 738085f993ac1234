# demos/embed: a user's own ODE program that links railode (embed.c).  Two ways to build it:
#   inside railode's build (demos/CMakeLists.txt adds this folder): links the build tree;
#   standalone, as a user would, against an installed railode:
#     cmake -S demos/embed -B build-embed -DCMAKE_PREFIX_PATH=/where/railode/is/installed
#     cmake --build build-embed && build-embed/embed --spans 6
#   with -DEMBED_WITH_PKG_CONFIG=ON it takes railode from pkg-config (railode.pc) instead of
#   its CMake package (find_package(railode CONFIG)).
cmake_minimum_required(VERSION 3.16)
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  project(railode_embed LANGUAGES C)
  set(CMAKE_C_STANDARD 11)
  set(CMAKE_C_STANDARD_REQUIRED ON)
  option(EMBED_WITH_PKG_CONFIG "Find railode with pkg-config instead of its CMake package" OFF)
  if(EMBED_WITH_PKG_CONFIG)
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(RAILODE REQUIRED railode)
    # railode's libraries are static: link with the --static flags (Libs.private too)
    add_library(railode_from_pc INTERFACE)
    target_compile_options(railode_from_pc INTERFACE ${RAILODE_STATIC_CFLAGS})
    target_link_libraries(railode_from_pc INTERFACE ${RAILODE_STATIC_LDFLAGS})
    add_library(railode::railode ALIAS railode_from_pc)
  else()
    find_package(railode 0.1 CONFIG REQUIRED)
  endif()
elseif(NOT TARGET railode::railode)
  return() # inside railode's build without the plugin (RAILODE_BUILD_PLUGIN=OFF)
endif()

add_executable(embed embed.c)
target_link_libraries(embed PRIVATE railode::railode)
