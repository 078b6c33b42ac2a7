# The Python bindings' tests: unittest with the system's python3, against
# the library found by find_package(shoulder_ik) (its file handed to the
# bindings by SHOULDER_IK_LIBRARY). Built: only a stand-in library of
# another ABI.
cmake_minimum_required(VERSION 3.16)
project(shoulder_ik_python LANGUAGES C)
find_package(shoulder_ik 0.2 CONFIG REQUIRED)
find_package(Python3 3.8 COMPONENTS Interpreter REQUIRED)
enable_testing()
# A stand-in library of another ABI, which the bindings must refuse.
add_library(sik_other_abi SHARED other_abi.c)
add_test(NAME python_bindings
         COMMAND "${CMAKE_COMMAND}" -E env PYTHONDONTWRITEBYTECODE=1 "SHOULDER_IK_LIBRARY=$<TARGET_FILE:shoulder_ik::shoulder_ik>"
                 "SIK_OTHER_ABI_LIBRARY=$<TARGET_FILE:sik_other_abi>"
                 "${Python3_EXECUTABLE}" -m unittest -v test_shoulder_ik
         WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
add_test(NAME python_conformance
         COMMAND "${CMAKE_COMMAND}" -E env PYTHONDONTWRITEBYTECODE=1 "SHOULDER_IK_LIBRARY=$<TARGET_FILE:shoulder_ik::shoulder_ik>"
                 "${Python3_EXECUTABLE}" test_conformance.py "${CMAKE_CURRENT_SOURCE_DIR}/../../../conformance/vectors.csv"
         WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
set_tests_properties(python_conformance PROPERTIES PASS_REGULAR_EXPRESSION "python conformance: [0-9]+ cases, 0 failed")
# The wheel (make_wheel.py) of the library, installed by pip into a virtual
# environment, and the tests above run against the installed package.
add_test(NAME python_wheel
         COMMAND "${CMAKE_COMMAND}" -E env "SIK_OTHER_ABI_LIBRARY=$<TARGET_FILE:sik_other_abi>"
                 "${Python3_EXECUTABLE}" test_wheel.py "$<TARGET_FILE:shoulder_ik::shoulder_ik>"
                 "${CMAKE_CURRENT_BINARY_DIR}/wheel" "${CMAKE_CURRENT_SOURCE_DIR}/../../../conformance/vectors.csv"
         WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
set_tests_properties(python_wheel PROPERTIES PASS_REGULAR_EXPRESSION "unit tests and conformance vectors passed")
# The type annotations: mypy --strict on the bindings and the example, and
# the misuses it must refuse (test_types.py), with SIK_MYPY (a mypy, as
# .ci/test-all.sh installs from PyPI into a venv).
set(SIK_MYPY "" CACHE FILEPATH "mypy for the type annotations' test (optional)")
if(SIK_MYPY)
    add_test(NAME python_types COMMAND "${Python3_EXECUTABLE}" test_types.py "${SIK_MYPY}"
             WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
    set_tests_properties(python_types PROPERTIES PASS_REGULAR_EXPRESSION "python types: .* each refused")
endif()
# The example runs to its last row (the arm straight up, from arm mode).
add_test(NAME python_example_elevation_sweep
         COMMAND "${CMAKE_COMMAND}" -E env PYTHONDONTWRITEBYTECODE=1 "SHOULDER_IK_LIBRARY=$<TARGET_FILE:shoulder_ik::shoulder_ik>"
                 "${Python3_EXECUTABLE}" ../examples/elevation_sweep.py 40 10
         WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
set_tests_properties(python_example_elevation_sweep PROPERTIES
                     PASS_REGULAR_EXPRESSION "paper,120,40,[-0-9.,]+\narm,120,40,[-0-9.,]+\narm,130,40,.*\narm,180,40,[-0-9.,]+")
# The Python snippets of the README and of this folder's README, run as a
# reader would run them, each between a prelude of what it takes as given and
# an epilogue that checks what it answered (snippets/); the first README's
# against the scapular plane's golden SC at 90 deg (docs/conventions.md).
# Each runs in a folder of its own that holds my_table.csv, the table of
# one's own that the calls snippet reads (a copy of the shipped one).
include("${CMAKE_CURRENT_SOURCE_DIR}/../../../ffi_tests/snippets/snippet_text.cmake")
configure_file("${CMAKE_CURRENT_SOURCE_DIR}/../../../data/ludewig2009.csv"
               "${CMAKE_CURRENT_BINARY_DIR}/snippets/my_table.csv" COPYONLY)
function(sik_python_snippet name readme)
    sik_snippet_text("${readme}" ${name} body)
    set(source "# Generated from ${readme}, snippet ${name}: do not edit.\n")
    foreach(part prelude epilogue)
        set(${part} "")
        if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/snippets/${name}_${part}.py")
            file(READ "${CMAKE_CURRENT_SOURCE_DIR}/snippets/${name}_${part}.py" ${part})
        endif()
    endforeach()
    file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/snippets/snippet_${name}.py" "${source}${prelude}${body}${epilogue}")
    add_test(NAME python_snippet_${name}
             COMMAND "${CMAKE_COMMAND}" -E env PYTHONDONTWRITEBYTECODE=1
                     "SHOULDER_IK_LIBRARY=$<TARGET_FILE:shoulder_ik::shoulder_ik>"
                     "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}/.."
                     "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_BINARY_DIR}/snippets/snippet_${name}.py"
             WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/snippets")
    set_tests_properties(python_snippet_${name} PROPERTIES
                         PASS_REGULAR_EXPRESSION "python snippet: " SKIP_RETURN_CODE 77)
endfunction()
sik_python_snippet(ten_lines_python "${CMAKE_CURRENT_SOURCE_DIR}/../../../README.md")
sik_python_snippet(python_calls "${CMAKE_CURRENT_SOURCE_DIR}/../README.md")
sik_python_snippet(python_numpy_batch "${CMAKE_CURRENT_SOURCE_DIR}/../README.md")
sik_python_snippet(python_rig "${CMAKE_CURRENT_SOURCE_DIR}/../README.md")
