# SPDX-License-Identifier: MIT OR Apache-2.0
# The documentation's code snippets as programs, so that what a reader copies
# compiles and runs: each fenced block after a line
#   <!-- snippet: NAME -->
# in README.md or docs/rigging.md is read at configure time (CMake configures
# again when either changes), its #include lines put at the top of a file,
# the rest into main() between an optional prelude (what the snippet takes as
# given) and epilogue (what is checked after it), and run by ctest as
# snippet_NAME. Snippets are fragments, so unused variables are allowed.

set(_sik_snippet_dir "${CMAKE_CURRENT_LIST_DIR}")

include("${CMAKE_CURRENT_LIST_DIR}/snippet_text.cmake")

# sik_snippet(NAME FILE LANGUAGE c|cxx [PRELUDE file] [EPILOGUE file] [GLM])
function(sik_snippet name file)
    cmake_parse_arguments(SNIP "GLM" "LANGUAGE;PRELUDE;EPILOGUE" "" ${ARGN})
    sik_snippet_text("${file}" "${name}" body)
    sik_snippet_hoist_includes(body includes)
    set(source "/* Generated from ${file}, snippet ${name}: do not edit. */\n${includes}")
    if(SNIP_LANGUAGE STREQUAL "cxx")
        # The C++ snippets' paragraphs name the wrapper's header; some blocks leave it out.
        string(APPEND source "#include <shoulder_ik.hpp>\n")
        set(extension cpp)
    else()
        set(extension c)
    endif()
    string(APPEND source "#include \"support.h\"\nint main(void) {\n")
    if(SNIP_PRELUDE)
        string(APPEND source "#include \"${SNIP_PRELUDE}\"\n")
    endif()
    string(APPEND source "${body}")
    if(SNIP_EPILOGUE)
        string(APPEND source "#include \"${SNIP_EPILOGUE}\"\n")
    endif()
    string(APPEND source "return 0;\n}\n")
    set(path "${CMAKE_CURRENT_BINARY_DIR}/snippets/snippet_${name}.${extension}")
    file(WRITE "${path}" "${source}")
    sik_test(snippet_${name} "${path}")
    target_include_directories(snippet_${name} PRIVATE "${_sik_snippet_dir}")
    target_compile_options(snippet_${name} PRIVATE -Wno-unused-variable -Wno-unused-but-set-variable)
    if(SNIP_GLM)
        target_link_libraries(snippet_${name} PRIVATE glm::glm)
    endif()
endfunction()

set(_sik_readme "${CMAKE_CURRENT_LIST_DIR}/../../README.md")
set(_sik_rigging "${CMAKE_CURRENT_LIST_DIR}/../../docs/rigging.md")
sik_snippet(ten_lines_c "${_sik_readme}" LANGUAGE c)
sik_snippet(ten_lines_cpp "${_sik_readme}" LANGUAGE cxx GLM)
sik_snippet(rig_mode_c "${_sik_readme}" LANGUAGE c PRELUDE rig_prelude.inc EPILOGUE rig_epilogue.inc)
sik_snippet(c_api_c "${_sik_readme}" LANGUAGE c)
sik_snippet(c_api_cpp "${_sik_readme}" LANGUAGE cxx GLM PRELUDE cpp_api_prelude.inc)
sik_snippet(rigging_c "${_sik_rigging}" LANGUAGE c PRELUDE rig_prelude.inc EPILOGUE rig_epilogue.inc)
