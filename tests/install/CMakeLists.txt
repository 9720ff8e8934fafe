# A consumer of an installed smap: find_package(smap) from a `cmake --install` prefix, as a user's
# project would, linking the shared and the static library. Built and run by tests/install/run.sh;
# not part of the main build.
cmake_minimum_required(VERSION 3.16)
project(smap_consumer LANGUAGES C CXX)

find_package(smap 0.1 REQUIRED CONFIG)

add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE smap::smap)
# The static library is C++ inside: CMake links it with the C++ driver (its link language).
add_executable(consumer_static consumer.c)
target_link_libraries(consumer_static PRIVATE smap::smap_static)
set_target_properties(consumer consumer_static PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
