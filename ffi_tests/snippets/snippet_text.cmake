# SPDX-License-Identifier: MIT OR Apache-2.0
# sik_snippet_text(FILE NAME OUT): the body of the fenced code block right
# below the line "<!-- snippet: NAME -->" in FILE (README.md, docs/*.md), read
# at configure time; CMake configures again when FILE changes. Shared by the
# C suites (readme_snippets.cmake) and the bindings' tests (C#, Python,
# Blender, Unreal), each of which runs the snippets of its language; C and
# C++ ones put their #include lines first with sik_snippet_hoist_includes.

function(sik_snippet_text file name out)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${file}")
    file(READ "${file}" text)
    set(marker "<!-- snippet: ${name} -->")
    string(FIND "${text}" "${marker}" at)
    if(at EQUAL -1)
        message(FATAL_ERROR "${file}: no snippet marker '${name}'")
    endif()
    string(LENGTH "${marker}" marker_length)
    math(EXPR at "${at} + ${marker_length}")
    string(SUBSTRING "${text}" ${at} -1 rest)
    # The marker's line end, LF or CRLF (a checkout with Windows line ends).
    string(REGEX REPLACE "^\r?\n" "" rest "${rest}")
    string(FIND "${rest}" "```" fence)
    if(NOT fence EQUAL 0)
        message(FATAL_ERROR "${file}: snippet '${name}': its marker must stand right above a fenced block")
    endif()
    string(FIND "${rest}" "\n" line_end)
    math(EXPR line_end "${line_end} + 1")
    string(SUBSTRING "${rest}" ${line_end} -1 rest)
    string(FIND "${rest}" "\n```" close)
    if(close EQUAL -1)
        message(FATAL_ERROR "${file}: snippet '${name}': its block is not closed")
    endif()
    math(EXPR close "${close} + 1")
    string(SUBSTRING "${rest}" 0 ${close} body)
    set(${out} "${body}" PARENT_SCOPE)
endfunction()


# sik_snippet_hoist_includes(BODY INCLUDES): the #include lines of the C or
# C++ snippet in variable BODY (<...> or "...", LF or CRLF) moved out of it,
# in order, into variable INCLUDES, so that the rest can go inside a function.
function(sik_snippet_hoist_includes body_var includes_var)
    set(include_line "#include [<\"][^>\"\n]+[>\"]\r?\n")
    string(REGEX MATCHALL "${include_line}" includes "${${body_var}}")
    string(REGEX REPLACE "${include_line}" "" body "${${body_var}}")
    # MATCHALL's list separators; an include line holds no semicolon.
    string(REPLACE ";" "" includes "${includes}")
    set(${body_var} "${body}" PARENT_SCOPE)
    set(${includes_var} "${includes}" PARENT_SCOPE)
endfunction()
