# The Blender add-on's tests: Blender in the background (-b) with its own
# Python, against the library found by find_package(shoulder_ik) (handed to
# the bindings by SHOULDER_IK_LIBRARY). With SIK_BLENDER_ADDON_ZIP (the zip
# .ci/build-platforms.sh stages), also that zip installed by Blender's add-on
# installer into an empty user folder and baked with nothing else on the path;
# with SIK_BVH_CLIP and SIK_BVH_SHOULDERS, the example pipeline
# (examples/bake_clip.py) against the Rust example bvh_shoulders on one BVH
# clip, and on FBX and glTF files.
cmake_minimum_required(VERSION 3.18)
project(shoulder_ik_blender LANGUAGES C)
find_package(shoulder_ik 0.2 CONFIG REQUIRED)
find_program(BLENDER_EXECUTABLE blender REQUIRED)
set(SIK_BLENDER_ADDON_ZIP "" CACHE FILEPATH "The staged add-on zip to install and test (optional)")
set(SIK_BVH_CLIP "" CACHE FILEPATH "A BVH clip (bvh_shoulders --generate) for the pipeline test (optional)")
set(SIK_BVH_SHOULDERS "" CACHE FILEPATH "That clip through the Rust example bvh_shoulders (with SIK_BVH_CLIP)")
enable_testing()
set(tests_dir "${CMAKE_CURRENT_SOURCE_DIR}")
set(blender_run "${BLENDER_EXECUTABLE}" -b --factory-startup --python-exit-code 1 --python)
# Blender with the library under test and the repository's add-on and bindings on its path.
set(blender_repository_run "${CMAKE_COMMAND}" -E env PYTHONDONTWRITEBYTECODE=1
    "SHOULDER_IK_LIBRARY=$<TARGET_FILE:shoulder_ik::shoulder_ik>"
    "PYTHONPATH=${tests_dir}/../../python:${tests_dir}/..:${tests_dir}" ${blender_run})
add_test(NAME blender_addon
         COMMAND ${blender_repository_run} "${tests_dir}/test_addon.py"
         WORKING_DIRECTORY "${tests_dir}")
set_tests_properties(blender_addon PROPERTIES PASS_REGULAR_EXPRESSION "Ran [0-9]+ tests in [0-9.]+s\n\nOK")
if(SIK_BVH_CLIP AND SIK_BVH_SHOULDERS)
    # examples/bake_clip.py: on the clip against the Rust example's output,
    # and on FBX and glTF files of the test's own character.
    add_test(NAME blender_clip_pipeline
             COMMAND ${blender_repository_run} "${tests_dir}/test_clips.py" --
                     "${SIK_BVH_CLIP}" "${SIK_BVH_SHOULDERS}" "${CMAKE_CURRENT_BINARY_DIR}/clips"
             WORKING_DIRECTORY "${tests_dir}")
    set_tests_properties(blender_clip_pipeline PROPERTIES PASS_REGULAR_EXPRESSION "clip pipeline: bvh, fbx and glb checked")
endif()
if(SIK_BLENDER_ADDON_ZIP)
    set(user_scripts "${CMAKE_CURRENT_BINARY_DIR}/user_scripts")
    add_test(NAME blender_addon_installed
             COMMAND "${CMAKE_COMMAND}" -E env --unset=SHOULDER_IK_LIBRARY PYTHONDONTWRITEBYTECODE=1
                     "BLENDER_USER_SCRIPTS=${user_scripts}" "PYTHONPATH=${tests_dir}"
                     ${blender_run} "${tests_dir}/test_installed.py" -- "${SIK_BLENDER_ADDON_ZIP}")
    set_tests_properties(blender_addon_installed PROPERTIES PASS_REGULAR_EXPRESSION "installed add-on: .* frames baked")
endif()
