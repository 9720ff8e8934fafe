# A consumer of an installed smap: find_package(smap) from a `cmake --install` prefix, as a user's
# project would. Built and run by tests/install/run.sh; not part of the main build.
cmake_minimum_required(VERSION 3.16)
project(smap_consumer LANGUAGES C)

find_package(smap 0.1 REQUIRED CONFIG)

add_executable(consumer consumer.c)
target_link_libraries(consumer PRIVATE smap::smap)
set_target_properties(consumer PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
