cmake_minimum_required(VERSION 3.16)
project(smap VERSION 0.4.0 LANGUAGES C CXX)

# One source tree, two targets: native (static + shared library, CLI, tests, benchmarks) and
# WebAssembly via `emcmake cmake` (ES module smap.mjs + .wasm, and the test suite under Node).

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
# As a subproject (add_subdirectory, FetchContent) smap builds its libraries only, and leaves
# the parent's build type and compiler launcher alone.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(SMAP_TOP_LEVEL ON)
else()
  set(SMAP_TOP_LEVEL OFF)
endif()
if(SMAP_TOP_LEVEL)
  # Several build trees (native, sanitizers, wasm) compile the same Eigen-heavy sources: share them.
  find_program(SMAP_CCACHE ccache)
  if(SMAP_CCACHE AND NOT EMSCRIPTEN)
    set(CMAKE_C_COMPILER_LAUNCHER ${SMAP_CCACHE})
    set(CMAKE_CXX_COMPILER_LAUNCHER ${SMAP_CCACHE})
  endif()
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
  endif()
endif()

option(SMAP_BUILD_TESTS "Build the doctest suite" ${SMAP_TOP_LEVEL})
option(SMAP_BUILD_CLI "Build the smap command" ${SMAP_TOP_LEVEL})
option(SMAP_BUILD_BENCH "Build the benchmarks" ${SMAP_TOP_LEVEL})
option(SMAP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SMAP_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(SMAP_BUILD_MUTANTS "Build the deliberately broken test programs of scripts/mutants.sh" OFF)
# A separate WebAssembly variant (its own build tree): a SharedArrayBuffer heap shared with Web
# Workers, which browsers grant only to cross-origin isolated pages, so the default stays without.
option(SMAP_WASM_THREADS "WebAssembly: build with threads (smap_core_mt.mjs)" OFF)
set(SMAP_WASM_MAX_THREADS 4 CACHE STRING "WebAssembly with threads: most threads one parallel loop uses")
# Unity batches: most of a source's compile time is Eigen's headers and the templates it
# instantiates, which eight sources compiled as one pay once. A full build takes about 40% less
# CPU; an edit recompiles its batch. OFF compiles one source at a time.
option(SMAP_UNITY_BUILD "Compile the library and the tests in batches of eight sources" ON)
if(SMAP_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

# --- dependencies: Debian packages, found on the system, never downloaded -----------------
find_package(Eigen3 3.3 QUIET NO_MODULE)
if(TARGET Eigen3::Eigen AND NOT EMSCRIPTEN)
  get_target_property(SMAP_EIGEN_INCLUDE Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
else()
  find_path(SMAP_EIGEN_INCLUDE Eigen/Core PATHS /usr/include/eigen3 NO_CMAKE_FIND_ROOT_PATH REQUIRED)
endif()
find_path(SMAP_TINYGLTF_DIR tiny_gltf.h PATHS /usr/include NO_CMAKE_FIND_ROOT_PATH REQUIRED)
find_path(SMAP_NLOHMANN_DIR nlohmann/json.hpp PATHS /usr/include NO_CMAKE_FIND_ROOT_PATH REQUIRED)
find_path(SMAP_STB_DIR stb_image.h PATHS /usr/include/stb NO_CMAKE_FIND_ROOT_PATH REQUIRED)
find_path(SMAP_DOCTEST_DIR doctest.h PATHS /usr/include/doctest NO_CMAKE_FIND_ROOT_PATH)

# Debian puts tiny_gltf.h and nlohmann/ directly in /usr/include; adding /usr/include to a
# wasm build would shadow Emscripten's libc++, so stage just those headers in the build tree.
set(SMAP_STAGED_INCLUDE ${PROJECT_BINARY_DIR}/staged-include)
file(MAKE_DIRECTORY ${SMAP_STAGED_INCLUDE})
file(CREATE_LINK ${SMAP_TINYGLTF_DIR}/tiny_gltf.h ${SMAP_STAGED_INCLUDE}/tiny_gltf.h SYMBOLIC)
file(CREATE_LINK ${SMAP_NLOHMANN_DIR}/nlohmann ${SMAP_STAGED_INCLUDE}/nlohmann SYMBOLIC)

# --- warnings and sanitizers ---------------------------------------------------------------
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(SMAP_WARNINGS -Wall -Wextra -Wno-unused-parameter)
endif()
if(SMAP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_compile_options(-fsanitize-ignorelist=${PROJECT_SOURCE_DIR}/cmake/sanitizer-ignorelist.txt)
  endif()
endif()
if(EMSCRIPTEN)
  # The library throws smap::Error internally and catches it at the C ABI. Native wasm
  # exceptions (Node >= 17, Chrome/Chromium >= 95, Firefox >= 100, Safari >= 15.2): Emscripten's
  # default JavaScript-based exceptions route every call that may throw through a JS trampoline,
  # which made the sphere maps three times slower than native.
  add_compile_options(-fwasm-exceptions)
  add_link_options(-fwasm-exceptions)
  # Fixed-width SIMD (Node >= 16.4, Chrome >= 91, Firefox >= 89, Safari >= 16.4): two-lane double
  # kernels (src/volume) and the auto-vectorizer, as SSE2 gives the native build.
  add_compile_options(-msimd128)
  add_link_options(-msimd128)
  if(SMAP_WASM_THREADS)
    if(NOT SMAP_WASM_MAX_THREADS MATCHES "^[1-9][0-9]*$")
      message(FATAL_ERROR "SMAP_WASM_MAX_THREADS must be a positive integer, not '${SMAP_WASM_MAX_THREADS}'")
    endif()
    # Every object, not only src/volume: shared memory needs atomics and bulk memory throughout,
    # and wasm-ld refuses to mix objects built with and without them.
    add_compile_options(-pthread)
    # A Worker started while the caller blocks in join would never start (a browser's main thread
    # must return to its event loop first), so all of them are started with the module, and
    # src/core/parallel.h never asks for more: the pool plus the calling thread. STRICT=2 turns
    # an exhausted pool into EAGAIN, which parallel.h absorbs, instead of a deadlock.
    math(EXPR smap_wasm_pool "${SMAP_WASM_MAX_THREADS} - 1")
    add_compile_definitions(SMAP_WASM_MAX_THREADS=${SMAP_WASM_MAX_THREADS})
    add_link_options(-pthread -sPTHREAD_POOL_SIZE=${smap_wasm_pool} -sPTHREAD_POOL_SIZE_STRICT=2)
  endif()
endif()

# --- the library ----------------------------------------------------------------------------
file(GLOB_RECURSE SMAP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
add_library(smap_objects OBJECT ${SMAP_SOURCES})
target_include_directories(smap_objects PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_include_directories(smap_objects SYSTEM PUBLIC
  $<BUILD_INTERFACE:${SMAP_EIGEN_INCLUDE}>
  $<BUILD_INTERFACE:${SMAP_STAGED_INCLUDE}>
  $<BUILD_INTERFACE:${SMAP_STB_DIR}>)
target_compile_definitions(smap_objects PRIVATE SMAP_BUILDING_LIBRARY)
target_compile_options(smap_objects PRIVATE ${SMAP_WARNINGS})
if(NOT EMSCRIPTEN)
  find_package(Threads REQUIRED)
  target_link_libraries(smap_objects PUBLIC Threads::Threads)
endif()

add_library(smap_static STATIC $<TARGET_OBJECTS:smap_objects>)
set_target_properties(smap_static PROPERTIES OUTPUT_NAME smap)
# Inside the build the CLI, tests and benchmarks also see src/ and the header-only libraries;
# installed, the static library offers smap.h and needs the thread library.
target_link_libraries(smap_static PUBLIC $<BUILD_INTERFACE:smap_objects>)
if(NOT EMSCRIPTEN)
  target_link_libraries(smap_static INTERFACE $<INSTALL_INTERFACE:Threads::Threads>)
endif()
target_include_directories(smap_static INTERFACE $<INSTALL_INTERFACE:include>)
add_library(smap::smap_static ALIAS smap_static)

if(NOT EMSCRIPTEN)
  add_library(smap SHARED $<TARGET_OBJECTS:smap_objects>)
  set_target_properties(smap PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  target_include_directories(smap INTERFACE $<INSTALL_INTERFACE:include> $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
  if(NOT SMAP_SANITIZE)
    # Only smap_* leaves the shared library; everything else (Eigen, tinygltf, stb) stays inside.
    target_link_options(smap PRIVATE -Wl,--version-script=${PROJECT_SOURCE_DIR}/src/capi/exports.map -Wl,--no-undefined)
  endif()
  find_package(Threads REQUIRED)
  target_link_libraries(smap PRIVATE Threads::Threads)
  add_library(smap::smap ALIAS smap)
endif()

# --- command line, tests, benchmarks, fuzzers ------------------------------------------------
# The test and benchmark programs of a wasm build are Node programs reading the checkout's files.
set(SMAP_NODE_PROGRAM_LINK_OPTIONS -sNODERAWFS=1 -sEXIT_RUNTIME=1 -sWASM_ASYNC_COMPILATION=0
    -sALLOW_MEMORY_GROWTH=1 -sMAXIMUM_MEMORY=4GB -sTOTAL_STACK=4MB)
# The test programs link at -O1 (their objects are compiled as the library's): binaryen's -O3 pass
# over the 6 MB suite took 43 s of the link and changed nothing measurable in its run time. The
# module users load and the benchmarks keep -O3.
set(SMAP_NODE_TEST_LINK_OPTIONS ${SMAP_NODE_PROGRAM_LINK_OPTIONS} -O1)
if(SMAP_BUILD_CLI AND NOT EMSCRIPTEN)
  file(GLOB SMAP_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cli/*.cpp)
  add_executable(smap_cli ${SMAP_CLI_SOURCES})
  set_target_properties(smap_cli PROPERTIES OUTPUT_NAME smap)
  target_link_libraries(smap_cli PRIVATE smap_static)
  target_compile_options(smap_cli PRIVATE ${SMAP_WARNINGS})
endif()

if(SMAP_BUILD_TESTS)
  enable_testing()
  # doctest's runner and the shared test helpers, compiled once for every test program.
  add_library(smap_test_main OBJECT ${PROJECT_SOURCE_DIR}/tests/main.cpp ${PROJECT_SOURCE_DIR}/tests/test_support.cpp)
  target_link_libraries(smap_test_main PUBLIC smap_static)
  target_include_directories(smap_test_main SYSTEM PUBLIC ${SMAP_DOCTEST_DIR})
  target_include_directories(smap_test_main PUBLIC ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(smap_test_main PUBLIC SMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(smap_test_main PRIVATE ${SMAP_WARNINGS})
  file(GLOB_RECURSE SMAP_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/*.cpp)
  list(REMOVE_ITEM SMAP_TEST_SOURCES ${PROJECT_SOURCE_DIR}/tests/main.cpp ${PROJECT_SOURCE_DIR}/tests/test_support.cpp)
  add_executable(smap_tests ${SMAP_TEST_SOURCES})
  target_link_libraries(smap_tests PRIVATE smap_test_main)
  target_compile_options(smap_tests PRIVATE ${SMAP_WARNINGS})
  # Two ctest shards of about equal time, so that `ctest --parallel 2` keeps both cores busy: the
  # surface-map suite, and every other suite (a new suite lands there, so none is left out).
  # Balanced under AddressSanitizer, the slowest run: there the surface maps take 156 s and the
  # rest 165 s (uniformization 14 s, apps 12 s).
  set(SMAP_TEST_MAP_SUITES "surfacemap")
  if(EMSCRIPTEN)
    target_link_options(smap_tests PRIVATE ${SMAP_NODE_TEST_LINK_OPTIONS})
    add_test(NAME smap_tests_wasm_maps COMMAND node --no-experimental-fetch $<TARGET_FILE:smap_tests> -ts=${SMAP_TEST_MAP_SUITES})
    add_test(NAME smap_tests_wasm_others COMMAND node --no-experimental-fetch $<TARGET_FILE:smap_tests> -tse=${SMAP_TEST_MAP_SUITES})
    if(SMAP_WASM_THREADS)
      # Threads change src/volume's parallel loop and nothing else: its tests alone check the
      # variant (scripts/test.sh wasm-mt) without compiling the whole suite a second time.
      file(GLOB SMAP_VOLUME_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/volume/*.cpp)
      add_executable(smap_volume_tests ${SMAP_VOLUME_TEST_SOURCES})
      target_link_libraries(smap_volume_tests PRIVATE smap_test_main)
      target_compile_options(smap_volume_tests PRIVATE ${SMAP_WARNINGS})
      target_link_options(smap_volume_tests PRIVATE ${SMAP_NODE_TEST_LINK_OPTIONS})
      add_test(NAME smap_volume_tests_wasm_mt COMMAND node --no-experimental-fetch $<TARGET_FILE:smap_volume_tests>)
    endif()
  else()
    add_test(NAME smap_tests_maps COMMAND smap_tests -ts=${SMAP_TEST_MAP_SUITES})
    add_test(NAME smap_tests_others COMMAND smap_tests -tse=${SMAP_TEST_MAP_SUITES})
    if(TARGET smap_cli)
      add_test(NAME smap_cli_tests COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/test_cli.sh $<TARGET_FILE:smap_cli>)
      add_test(NAME smap_cli_map_tests COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/test_cli_maps.sh $<TARGET_FILE:smap_cli>)
      add_test(NAME smap_cli_signature_tests COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/test_cli_signature.sh $<TARGET_FILE:smap_cli>)
    endif()
    # The C header must stand alone as C99.
    add_library(smap_c99_check OBJECT ${PROJECT_SOURCE_DIR}/tests/c/header_c99.c)
    target_include_directories(smap_c99_check PRIVATE ${PROJECT_SOURCE_DIR}/include)
    set_target_properties(smap_c99_check PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
    target_compile_options(smap_c99_check PRIVATE -Wall -Wextra -pedantic -Werror)
  endif()
endif()

if(SMAP_BUILD_MUTANTS AND SMAP_BUILD_TESTS AND NOT EMSCRIPTEN)
  # Each mutant is one library source compiled with SMAP_MUTANT=k (a plausible bug, see the
  # #if blocks in those files) and linked ahead of smap_static, so that object replaces the
  # library's, with the test files that must catch it. scripts/mutants.sh runs them: every one
  # must fail.
  set(SMAP_MUTANTS
      "1|src/conformal/annulus_map.cpp|tests/conformal/test_annulus_map.cpp"
      "2|src/surfacemap/torus_map.cpp|tests/surfacemap/test_torus_map.cpp"
      "3|src/uniformization/ricci_flow.cpp|tests/uniformization/test_ricci_flow.cpp"
      "4|src/location/sphere_locator.cpp|tests/surfacemap/test_surface_map.cpp"
      "5|src/volume/mfs_domain.cpp|tests/volume/test_mfs_maps.cpp")
  foreach(mutant ${SMAP_MUTANTS})
    string(REPLACE "|" ";" fields "${mutant}")
    list(GET fields 0 number)
    list(GET fields 1 library_source)
    list(GET fields 2 test_source)
    set(target smap_mutant_${number})
    add_executable(${target} ${PROJECT_SOURCE_DIR}/${library_source} ${PROJECT_SOURCE_DIR}/${test_source})
    # The library's own copy of that source must be an archive member of its own, or the linker
    # pulls it in with the rest of a unity batch, next to the mutant's definitions.
    set_source_files_properties(${PROJECT_SOURCE_DIR}/${library_source} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
    target_link_libraries(${target} PRIVATE smap_test_main)
    target_compile_definitions(${target} PRIVATE SMAP_MUTANT=${number} SMAP_BUILDING_LIBRARY)
    target_compile_options(${target} PRIVATE ${SMAP_WARNINGS})
    set_target_properties(${target} PROPERTIES EXCLUDE_FROM_ALL TRUE)
  endforeach()
endif()

if(SMAP_BUILD_BENCH)
  file(GLOB SMAP_BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
  foreach(src ${SMAP_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE smap_static)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/bench)
    if(EMSCRIPTEN)
      target_link_options(${name} PRIVATE ${SMAP_NODE_PROGRAM_LINK_OPTIONS})
    endif()
  endforeach()
  # bench_corpus, bench_pants and bench_scale read the real-mesh corpus beside the checkout,
  # ../shared/meshes.
  target_compile_definitions(bench_corpus PRIVATE SMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_definitions(bench_pants PRIVATE SMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_definitions(bench_scale PRIVATE SMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

if(SMAP_FUZZ AND NOT EMSCRIPTEN)
  # The fuzzers exercise the loaders, writers and validation: they link their own copy of
  # src/io and src/mesh built with coverage instrumentation and AddressSanitizer (building only
  # these keeps `cmake --build --target fuzz_obj ...` quick).
  set(SMAP_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  file(GLOB SMAP_FUZZ_LIBRARY_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/io/*.cpp ${PROJECT_SOURCE_DIR}/src/mesh/*.cpp)
  # Debian's stb_image calls memcpy(NULL, ..., 0) on empty chunks (stbi__getn), which UBSan's
  # nonnull-attribute check stops on; the call copies nothing. Everything else stays checked.
  set_source_files_properties(${PROJECT_SOURCE_DIR}/src/io/image.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=nonnull-attribute)
  add_library(smap_fuzz_library STATIC ${SMAP_FUZZ_LIBRARY_SOURCES})
  target_include_directories(smap_fuzz_library PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src)
  target_include_directories(smap_fuzz_library SYSTEM PUBLIC ${SMAP_EIGEN_INCLUDE} ${SMAP_STAGED_INCLUDE} ${SMAP_STB_DIR})
  target_compile_options(smap_fuzz_library PRIVATE -fsanitize=fuzzer-no-link ${SMAP_FUZZ_FLAGS})
  file(GLOB SMAP_FUZZ_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/fuzz/*.cc)
  foreach(src ${SMAP_FUZZ_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE smap_fuzz_library)
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${SMAP_FUZZ_FLAGS})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer ${SMAP_FUZZ_FLAGS})
  endforeach()
endif()

# --- WebAssembly module -----------------------------------------------------------------------
if(EMSCRIPTEN)
  include(${PROJECT_SOURCE_DIR}/wasm/wasm.cmake)
endif()

# --- install: headers, libraries, CMake package, pkg-config ------------------------------------
if(NOT EMSCRIPTEN)
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  install(FILES ${PROJECT_SOURCE_DIR}/include/smap.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS smap smap_static EXPORT smapTargets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  if(TARGET smap_cli)
    install(TARGETS smap_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
  install(EXPORT smapTargets NAMESPACE smap:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/smap)
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/smapConfig.cmake.in
    ${PROJECT_BINARY_DIR}/smapConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/smap)
  # Any later 0.x satisfies a request for an earlier one: releases add calls and option fields
  # only at the end, and accept the option structs of earlier headers (smap.h's conventions).
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/smapConfigVersion.cmake COMPATIBILITY SameMajorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/smapConfig.cmake ${PROJECT_BINARY_DIR}/smapConfigVersion.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/smap)
  # The .pc file finds the prefix from its own location, so `cmake --install --prefix P` works.
  if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
    set(SMAP_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
  else()
    file(RELATIVE_PATH SMAP_PC_UP "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
    string(REGEX REPLACE "/$" "" SMAP_PC_UP "${SMAP_PC_UP}")
    set(SMAP_PC_PREFIX "\${pcfiledir}/${SMAP_PC_UP}")
  endif()
  configure_file(${PROJECT_SOURCE_DIR}/cmake/smap.pc.in ${PROJECT_BINARY_DIR}/smap.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/smap.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

  # The Python package: pure Python over the shared library (ctypes). The default folder is on
  # Debian's sys.path for the prefixes /usr and /usr/local; elsewhere PYTHONPATH names it.
  set(SMAP_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
      "Folder (relative to the prefix) where cmake --install puts the Python package smap")
  option(SMAP_INSTALL_PYTHON "cmake --install puts the Python package smap in SMAP_PYTHON_INSTALL_DIR" ON)
  # In the build tree, BUILD/python/smap is the source package, and finds BUILD/libsmap.so two
  # folders up: PYTHONPATH=BUILD/python imports it.
  file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/python)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/python/smap ${PROJECT_BINARY_DIR}/python/smap SYMBOLIC)
endif()
if(NOT EMSCRIPTEN AND SMAP_INSTALL_PYTHON)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/python/smap DESTINATION ${SMAP_PYTHON_INSTALL_DIR}
          FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
  if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}" OR IS_ABSOLUTE "${SMAP_PYTHON_INSTALL_DIR}")
    set(SMAP_PYTHON_TO_LIBDIR "${CMAKE_INSTALL_FULL_LIBDIR}")
  else()
    file(RELATIVE_PATH SMAP_PYTHON_TO_LIBDIR "/${SMAP_PYTHON_INSTALL_DIR}/smap" "/${CMAKE_INSTALL_LIBDIR}")
  endif()
  configure_file(${PROJECT_SOURCE_DIR}/cmake/smap_python_installed.py.in
                 ${PROJECT_BINARY_DIR}/python-install/_installed.py @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/python-install/_installed.py DESTINATION ${SMAP_PYTHON_INSTALL_DIR}/smap)
endif()
