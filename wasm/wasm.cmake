# smap WebAssembly module (included by CMakeLists.txt when EMSCRIPTEN).
#
# Produces, in the build directory:
#   smap_core.mjs + smap_core.wasm  the C ABI compiled by Emscripten: an ES module factory
#                                    (MODULARIZE + EXPORT_ES6) with growable memory
#   smap_constants.mjs, smap_layouts.mjs
#                                   the header's enum constants and struct layouts (generate.cmake)
#   smap.mjs and its modules        the JavaScript wrapper (copied from wasm/: SMAP_JS_MODULES)
#   *.d.mts                         their TypeScript declarations (copied from wasm/ likewise)
# These files together are the distributable: `import { createSmap } from './smap.mjs'`;
# `cmake --install` puts them all in <prefix>/share/smap/js. With SMAP_WASM_THREADS (a build
# tree of its own) the module is smap_core_mt.mjs + .wasm + .worker.js instead: the same C ABI
# on a shared heap, its volumetric kernels on Web Workers.
#
# The export list, the constants and the struct layouts are generated from include/smap.h at
# configure time, so a function, enum value or struct field another module declares there
# reaches JavaScript without editing this file (the header is a configure dependency: touching
# it re-runs the generation).

set(SMAP_HEADER ${PROJECT_SOURCE_DIR}/include/smap.h)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SMAP_HEADER} ${CMAKE_CURRENT_LIST_DIR}/generate.cmake)
set(SMAP_GENERATED_DIR ${PROJECT_BINARY_DIR})
include(${CMAKE_CURRENT_LIST_DIR}/generate.cmake)

# --- the module --------------------------------------------------------------------------------
# Linked straight from the library's objects (not the archive) so that nothing is dropped.
if(SMAP_WASM_THREADS)
  set(smap_core_name smap_core_mt)
else()
  set(smap_core_name smap_core)
endif()
# smap_layout_check.c only asserts that the generated layouts are the compiler's.
add_executable(smap_wasm $<TARGET_OBJECTS:smap_objects> ${SMAP_GENERATED_DIR}/smap_layout_check.c)
target_include_directories(smap_wasm PRIVATE ${PROJECT_SOURCE_DIR}/include)
set_target_properties(smap_wasm PROPERTIES OUTPUT_NAME ${smap_core_name} SUFFIX ".mjs" LINKER_LANGUAGE CXX
                      LINK_DEPENDS ${SMAP_WASM_EXPORTS_FILE})
target_link_options(smap_wasm PRIVATE
  -sMODULARIZE=1
  -sEXPORT_ES6=1
  -sEXPORT_NAME=createSmapCore
  # One artifact for browsers and Node: Node passes the .wasm bytes as wasmBinary (smap.mjs
  # does this), because Emscripten 3.1.6's Node path breaks with ES modules and Node's fetch.
  -sENVIRONMENT=web,worker
  # With threads too: Emscripten then warns that its JavaScript reads the heap through a check
  # for growth (-Wpthreads-mem-growth), which costs nothing here, since smap.mjs copies arrays
  # through views of its own that it re-creates after growth by any thread.
  -sALLOW_MEMORY_GROWTH=1
  -sMAXIMUM_MEMORY=2GB            # keeps every pointer below 2^31, so none turns negative in JS
  -sTOTAL_STACK=1MB
  -sALLOW_TABLE_GROWTH=1          # addFunction: JavaScript progress callbacks
  -sFILESYSTEM=0                  # the browser has no files; meshes come in as bytes
  -sNODEJS_CATCH_EXIT=0
  -sNODEJS_CATCH_REJECTION=0
  -sEXPORTED_FUNCTIONS=@${SMAP_WASM_EXPORTS_FILE}
  # Heap views listed explicitly: later Emscripten releases stop exporting them by default.
  -sEXPORTED_RUNTIME_METHODS=HEAPU8,HEAP32,HEAPU32,HEAPF32,HEAPF64,UTF8ToString,stringToUTF8,lengthBytesUTF8,addFunction,removeFunction)

# The wrapper's modules sit beside the core they import, and their declarations beside them
# (TypeScript finds smap_x.d.mts next to smap_x.mjs); each is copied on every build that changed it.
set(SMAP_JS_MODULES smap smap_runtime smap_structs smap_mesh smap_conformal smap_topology smap_uniformization
    smap_maps smap_signature smap_pants smap_volume)
set(smap_js_outputs "")
foreach(module IN LISTS SMAP_JS_MODULES)
  foreach(file ${module}.mjs ${module}.d.mts)
    add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/${file}
      COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/wasm/${file} ${PROJECT_BINARY_DIR}/${file}
      DEPENDS ${PROJECT_SOURCE_DIR}/wasm/${file}
      COMMENT "Copying the JavaScript wrapper's ${file}")
    list(APPEND smap_js_outputs ${PROJECT_BINARY_DIR}/${file})
  endforeach()
endforeach()
add_custom_target(smap_js ALL DEPENDS ${smap_js_outputs})
add_dependencies(smap_wasm smap_js)

# --- install: the distributable, one folder --------------------------------------------------
include(GNUInstallDirs)
set(SMAP_JS_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/smap/js)
install(FILES ${smap_js_outputs} ${SMAP_GENERATED_DIR}/smap_constants.mjs ${SMAP_GENERATED_DIR}/smap_layouts.mjs
        $<TARGET_FILE:smap_wasm> $<TARGET_FILE_DIR:smap_wasm>/${smap_core_name}.wasm
        DESTINATION ${SMAP_JS_INSTALL_DIR})
if(SMAP_WASM_THREADS)
  install(FILES $<TARGET_FILE_DIR:smap_wasm>/${smap_core_name}.worker.js DESTINATION ${SMAP_JS_INSTALL_DIR})
endif()
