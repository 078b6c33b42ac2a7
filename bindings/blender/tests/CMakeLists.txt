# The Blender add-on's tests: Blender in the background (-b) with its own
# Python, against the library found by find_package(shoulder_ik) (handed to
# the bindings by SHOULDER_IK_LIBRARY). With SIK_BLENDER_ADDON_ZIP (the zip
# .ci/build-platforms.sh stages), also that zip installed as users install it
# (an extension from Blender 4.2 on, a legacy add-on before) into an empty
# user folder and baked with nothing else on the path; with SIK_BVH_CLIP and
# SIK_BVH_SHOULDERS, the example pipeline (examples/bake_clip.py) against the
# Rust example bvh_shoulders on one BVH clip, and on FBX and glTF files.
#
# Each suite runs in the `blender` program found (Debian 12's is 3.4), and
# again in each Python of SIK_BPY_PYTHONS: Pythons with Blender's `bpy`
# module (the bpy wheels of PyPI; .ci/test-all.sh installs 4.2 LTS, 4.5 LTS
# and 5.0), as blender_<version>_<suite>.
cmake_minimum_required(VERSION 3.18)
project(shoulder_ik_blender LANGUAGES C)
find_package(shoulder_ik 0.2 CONFIG REQUIRED)
find_program(BLENDER_EXECUTABLE blender REQUIRED)
set(SIK_BLENDER_ADDON_ZIP "" CACHE FILEPATH "The staged add-on zip to install and test (optional)")
set(SIK_BVH_CLIP "" CACHE FILEPATH "A BVH clip (bvh_shoulders --generate) for the pipeline test (optional)")
set(SIK_BVH_SHOULDERS "" CACHE FILEPATH "That clip through the Rust example bvh_shoulders (with SIK_BVH_CLIP)")
set(SIK_BPY_PYTHONS "" CACHE STRING "Pythons with Blender's bpy module to run the suites in as well (a list)")
enable_testing()
set(tests_dir "${CMAKE_CURRENT_SOURCE_DIR}")

# The README's scripting snippet (the block below its "<!-- snippet:
# blender_script -->" line), read at configure time.
include("${CMAKE_CURRENT_SOURCE_DIR}/../../../ffi_tests/snippets/snippet_text.cmake")
sik_snippet_text("${CMAKE_CURRENT_SOURCE_DIR}/../README.md" blender_script _sik_blender_snippet)
set(snippet_file "${CMAKE_CURRENT_BINARY_DIR}/snippet_blender_script.py")
file(WRITE "${snippet_file}" "${_sik_blender_snippet}")

# The suites in one Blender: `run` runs a script in it (the script's
# arguments follow "--"), `prefix` starts the tests' names.
function(add_blender_suites prefix)
    set(run ${ARGN})
    # The library under test and the repository's add-on and bindings on the path.
    set(repository_run "${CMAKE_COMMAND}" -E env PYTHONDONTWRITEBYTECODE=1
        "SHOULDER_IK_LIBRARY=$<TARGET_FILE:shoulder_ik::shoulder_ik>"
        "PYTHONPATH=${tests_dir}/../../python:${tests_dir}/..:${tests_dir}" ${run})
    add_test(NAME ${prefix}_addon COMMAND ${repository_run} "${tests_dir}/test_addon.py"
             WORKING_DIRECTORY "${tests_dir}")
    set_tests_properties(${prefix}_addon PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "Ran [0-9]+ tests in [0-9.]+s\n\nOK")
    # The README's scripting snippet, as written, on a keyed armature.
    add_test(NAME ${prefix}_readme_snippet
             COMMAND ${repository_run} "${tests_dir}/test_snippet.py" -- "${snippet_file}"
             WORKING_DIRECTORY "${tests_dir}")
    set_tests_properties(${prefix}_readme_snippet PROPERTIES TIMEOUT 300
                         PASS_REGULAR_EXPRESSION "blender snippet: [0-9]+ frames baked")
    if(SIK_BVH_CLIP AND SIK_BVH_SHOULDERS)
        # examples/bake_clip.py: on the clip against the Rust example's output,
        # and on FBX and glTF files of the test's own character.
        add_test(NAME ${prefix}_clip_pipeline
                 COMMAND ${repository_run} "${tests_dir}/test_clips.py" --
                         "${SIK_BVH_CLIP}" "${SIK_BVH_SHOULDERS}" "${CMAKE_CURRENT_BINARY_DIR}/${prefix}_clips"
                 WORKING_DIRECTORY "${tests_dir}")
        set_tests_properties(${prefix}_clip_pipeline PROPERTIES TIMEOUT 300
                             PASS_REGULAR_EXPRESSION "clip pipeline: bvh, fbx and glb checked, and a folder")
    endif()
    if(SIK_BLENDER_ADDON_ZIP)
        # An empty user folder for the installers (legacy add-ons under
        # BLENDER_USER_SCRIPTS, extensions under BLENDER_USER_RESOURCES).
        set(user "${CMAKE_CURRENT_BINARY_DIR}/${prefix}_user")
        add_test(NAME ${prefix}_addon_installed
                 COMMAND "${CMAKE_COMMAND}" -E env --unset=SHOULDER_IK_LIBRARY PYTHONDONTWRITEBYTECODE=1
                         "BLENDER_USER_SCRIPTS=${user}" "BLENDER_USER_RESOURCES=${user}"
                         "PYTHONPATH=${tests_dir}:${tests_dir}/../examples"
                         ${run} "${tests_dir}/test_installed.py" -- "${SIK_BLENDER_ADDON_ZIP}")
        set_tests_properties(${prefix}_addon_installed PROPERTIES TIMEOUT 300
                             PASS_REGULAR_EXPRESSION "installed add-on: .* frames baked")
    endif()
endfunction()

add_blender_suites(blender "${BLENDER_EXECUTABLE}" -b --factory-startup --python-exit-code 1 --python)
foreach(python IN LISTS SIK_BPY_PYTHONS)
    execute_process(COMMAND "${python}" -c "import bpy; print('_'.join(map(str, bpy.app.version)))"
                    OUTPUT_VARIABLE bpy_version OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE bpy_found
                    ERROR_QUIET)
    if(NOT bpy_found EQUAL 0 OR bpy_version STREQUAL "")
        message(FATAL_ERROR "${python} has no bpy module (SIK_BPY_PYTHONS)")
    endif()
    add_blender_suites(blender_${bpy_version} "${python}")
endforeach()
