# smap WebAssembly module (included by CMakeLists.txt when EMSCRIPTEN).
#
# Produces, in the build directory:
#   smap_core.mjs + smap_core.wasm  the C ABI compiled by Emscripten: an ES module factory
#                                    (MODULARIZE + EXPORT_ES6) with growable memory
#   smap_constants.mjs              every SMAP_* enum constant of include/smap.h, by name, and
#                                   grouped by enum type
#   smap.mjs                        the JavaScript wrapper (copied from wasm/smap.mjs)
#   smap.d.mts                      its TypeScript declarations (copied from wasm/smap.d.mts)
# These files together are the distributable: `import { createSmap } from './smap.mjs'`.
# With SMAP_WASM_THREADS (a build tree of its own) the module is smap_core_mt.mjs + .wasm +
# .worker.js instead: the same C ABI on a shared heap, its volumetric kernels on Web Workers.
#
# The export list and the constants are generated from include/smap.h at configure time, so a
# function or enum value another module declares there is exported without editing this file
# (the header is a configure dependency: touching it re-runs the generation).

set(SMAP_HEADER ${PROJECT_SOURCE_DIR}/include/smap.h)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SMAP_HEADER})
file(READ ${SMAP_HEADER} smap_header_text)

# --- exported functions: every `SMAP_API <type> smap_name(` of the header, plus malloc/free ---
# (and mallinfo, whose in-use byte count lets JavaScript check that memory is given back)
# Comments are stripped first so that an example in a comment is never taken for a declaration.
string(REGEX REPLACE "/\\*([^*]|\\*+[^*/])*\\*+/" "" smap_header_code "${smap_header_text}")
string(REGEX REPLACE "//[^\n]*" "" smap_header_code "${smap_header_code}")
string(REGEX MATCHALL "SMAP_API[^;{}()]*[ \t\n*]smap_[A-Za-z0-9_]+[ \t\n]*\\(" smap_api_decls "${smap_header_code}")
set(smap_wasm_exports "\"_malloc\", \"_free\", \"_mallinfo\"")
set(SMAP_WASM_FUNCTIONS "")
foreach(decl IN LISTS smap_api_decls)
  string(REGEX MATCH "smap_[A-Za-z0-9_]+[ \t\n]*\\($" name "${decl}")
  string(REGEX REPLACE "[ \t\n]*\\($" "" name "${name}")
  list(APPEND SMAP_WASM_FUNCTIONS ${name})
  string(APPEND smap_wasm_exports ", \"_${name}\"")
endforeach()
list(LENGTH SMAP_WASM_FUNCTIONS smap_wasm_function_count)
if(smap_wasm_function_count EQUAL 0)
  message(FATAL_ERROR "wasm/wasm.cmake: found no SMAP_API functions in ${SMAP_HEADER}")
endif()
set(SMAP_WASM_EXPORTS_FILE ${PROJECT_BINARY_DIR}/smap_wasm_exports.json)
file(WRITE ${SMAP_WASM_EXPORTS_FILE}.tmp "[${smap_wasm_exports}]\n")
# configure_file rewrites only on change, so the link does not re-run when the list is the same.
configure_file(${SMAP_WASM_EXPORTS_FILE}.tmp ${SMAP_WASM_EXPORTS_FILE} COPYONLY)
message(STATUS "smap wasm: exporting ${smap_wasm_function_count} smap_* functions")

# --- constants: `SMAP_NAME = 123` inside the header's enums ---------------------------------------
string(REGEX MATCHALL "SMAP_[A-Z0-9_]+[ \t]*=[ \t]*-?[0-9]+" smap_enum_items "${smap_header_code}")
set(smap_constants_js "// Generated from include/smap.h by wasm/wasm.cmake; do not edit.\nexport const constants = Object.freeze({\n")
foreach(item IN LISTS smap_enum_items)
  string(REGEX REPLACE "[ \t]*=[ \t]*" ": " item "${item}")
  string(APPEND smap_constants_js "    ${item},\n")
endforeach()
string(APPEND smap_constants_js "});\n")
# --- the same grouped by the header's enum types, without their _MAX_ENUM sentinels, so that a
# name is looked up among its own type's values only ----------------------------------------------
string(REGEX MATCHALL "typedef enum smap_[a-z0-9_]+[ \t\n]*{[^}]*}" smap_enum_blocks "${smap_header_code}")
string(APPEND smap_constants_js "export const enums = Object.freeze({\n")
foreach(block IN LISTS smap_enum_blocks)
  string(REGEX MATCH "typedef enum (smap_[a-z0-9_]+)" enum_head "${block}")
  string(APPEND smap_constants_js "    ${CMAKE_MATCH_1}: Object.freeze({\n")
  string(REGEX MATCHALL "SMAP_[A-Z0-9_]+[ \t]*=[ \t]*-?[0-9]+" block_items "${block}")
  foreach(item IN LISTS block_items)
    if(NOT item MATCHES "_MAX_ENUM")
      string(REGEX REPLACE "[ \t]*=[ \t]*" ": " item "${item}")
      string(APPEND smap_constants_js "        ${item},\n")
    endif()
  endforeach()
  string(APPEND smap_constants_js "    }),\n")
endforeach()
string(APPEND smap_constants_js "});\n")
file(WRITE ${PROJECT_BINARY_DIR}/smap_constants.mjs.tmp "${smap_constants_js}")
configure_file(${PROJECT_BINARY_DIR}/smap_constants.mjs.tmp ${PROJECT_BINARY_DIR}/smap_constants.mjs COPYONLY)

# --- the module --------------------------------------------------------------------------------
# Linked straight from the library's objects (not the archive) so that nothing is dropped.
if(SMAP_WASM_THREADS)
  set(smap_core_name smap_core_mt)
else()
  set(smap_core_name smap_core)
endif()
add_executable(smap_wasm $<TARGET_OBJECTS:smap_objects>)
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

# The wrapper sits beside the module it imports, and its declarations beside it (TypeScript
# finds smap.d.mts next to smap.mjs); each is copied on every build that changed it.
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/smap.mjs
  COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/wasm/smap.mjs ${PROJECT_BINARY_DIR}/smap.mjs
  DEPENDS ${PROJECT_SOURCE_DIR}/wasm/smap.mjs
  COMMENT "Copying the JavaScript wrapper smap.mjs")
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/smap.d.mts
  COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/wasm/smap.d.mts ${PROJECT_BINARY_DIR}/smap.d.mts
  DEPENDS ${PROJECT_SOURCE_DIR}/wasm/smap.d.mts
  COMMENT "Copying the TypeScript declarations smap.d.mts")
add_custom_target(smap_js ALL DEPENDS ${PROJECT_BINARY_DIR}/smap.mjs ${PROJECT_BINARY_DIR}/smap.d.mts)
add_dependencies(smap_wasm smap_js)
