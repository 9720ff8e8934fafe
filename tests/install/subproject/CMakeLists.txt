# A project that builds smap as its subproject (add_subdirectory; FetchContent does the same):
# smap then builds its libraries only and leaves this project's build type and launcher alone.
# Configured and built by tests/install/run.sh with -DSMAP_SOURCE=<the checkout>.
cmake_minimum_required(VERSION 3.16)
project(smap_subproject_consumer LANGUAGES C CXX)

set(build_type "${CMAKE_BUILD_TYPE}")
add_subdirectory(${SMAP_SOURCE} smap)
if(NOT CMAKE_BUILD_TYPE STREQUAL build_type)
  message(FATAL_ERROR "smap as a subproject changed the build type from '${build_type}' to '${CMAKE_BUILD_TYPE}'")
endif()
foreach(target smap_tests smap_cli bench_load)
  if(TARGET ${target})
    message(FATAL_ERROR "smap as a subproject defines ${target}: tests, CLI and benchmarks belong to the top level")
  endif()
endforeach()

add_executable(consumer ${CMAKE_CURRENT_SOURCE_DIR}/../consumer.c)
target_link_libraries(consumer PRIVATE smap::smap)
set_target_properties(consumer PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
