# Checks of the Unreal module sample without the engine: the wrapper compiles
# and runs against stub UE types; the Build.cs rules compile against a stub UBT.
cmake_minimum_required(VERSION 3.16)
project(shoulder_ik_unreal LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(shoulder_ik 0.2 CONFIG REQUIRED)
add_executable(unreal_wrapper_test ShoulderIk/Source/ShoulderIk/Private/ShoulderIkSolver.cpp stub/test_unreal_wrapper.cpp)
target_include_directories(unreal_wrapper_test PRIVATE ShoulderIk/Source/ShoulderIk/Public stub)
target_compile_options(unreal_wrapper_test PRIVATE -Wall -Wextra -Werror)
target_link_libraries(unreal_wrapper_test PRIVATE shoulder_ik::shoulder_ik)
# The plugin's runtime module (FShoulderIkModule, FAnimNode_ShoulderIk) and
# editor node (UAnimGraphNode_ShoulderIk) against stand-in engine types, run
# on a stand-in mannequin through a clip.
add_executable(unreal_anim_node_test
    ShoulderIk/Source/ShoulderIk/Private/ShoulderIkModule.cpp
    ShoulderIk/Source/ShoulderIk/Private/AnimNode_ShoulderIk.cpp
    ShoulderIk/Source/ShoulderIkEditor/Private/AnimGraphNode_ShoulderIk.cpp
    stub/test_anim_node.cpp)
target_include_directories(unreal_anim_node_test PRIVATE
    ShoulderIk/Source/ShoulderIk/Public ShoulderIk/Source/ShoulderIkEditor/Public stub)
target_compile_options(unreal_anim_node_test PRIVATE -Wall -Wextra -Werror)
target_link_libraries(unreal_anim_node_test PRIVATE shoulder_ik::shoulder_ik)
enable_testing()
add_test(NAME unreal_wrapper COMMAND unreal_wrapper_test)
add_test(NAME unreal_anim_node COMMAND unreal_anim_node_test)
set_tests_properties(unreal_anim_node PROPERTIES PASS_REGULAR_EXPRESSION "anim node: [0-9]+ checks, 0 failed")
# The Build.cs rules, compiled against a stand-in UBT and run for Win64,
# Linux and LinuxArm64 against the staged plugin (.ci/build-platforms.sh).
set(SIK_UNREAL_PLUGIN "" CACHE PATH "The staged plugin (build/dist/unreal/ShoulderIk)")
find_program(MCS_EXECUTABLE mcs REQUIRED)
find_program(MONO_EXECUTABLE mono REQUIRED)
set(RULES_EXE "${CMAKE_CURRENT_BINARY_DIR}/rules.exe")
add_custom_command(
    OUTPUT "${RULES_EXE}"
    COMMAND "${MCS_EXECUTABLE}" -warnaserror+ -out:${RULES_EXE}
            "${CMAKE_CURRENT_SOURCE_DIR}/stub/UnrealBuildToolStub.cs"
            "${CMAKE_CURRENT_SOURCE_DIR}/ShoulderIk/Source/ShoulderIk/ShoulderIk.Build.cs"
            "${CMAKE_CURRENT_SOURCE_DIR}/ShoulderIk/Source/ShoulderIkEditor/ShoulderIkEditor.Build.cs"
    DEPENDS stub/UnrealBuildToolStub.cs ShoulderIk/Source/ShoulderIk/ShoulderIk.Build.cs
            ShoulderIk/Source/ShoulderIkEditor/ShoulderIkEditor.Build.cs)
add_custom_target(unreal_rules ALL DEPENDS "${RULES_EXE}")
if(SIK_UNREAL_PLUGIN)
    add_test(NAME unreal_build_rules
             COMMAND "${MONO_EXECUTABLE}" "${RULES_EXE}" "${SIK_UNREAL_PLUGIN}/Source/ShoulderIk")
    set_tests_properties(unreal_build_rules PROPERTIES PASS_REGULAR_EXPRESSION "[0-9]+ checks, 0 failed")
endif()
# The plugin README's FShoulderIkSolver snippet (below its "<!-- snippet:
# unreal_solver -->" line), read at configure time, in a main() against the
# stand-in engine types, with an epilogue that checks its answer.
include("${CMAKE_CURRENT_SOURCE_DIR}/../../ffi_tests/snippets/snippet_text.cmake")
sik_snippet_text("${CMAKE_CURRENT_SOURCE_DIR}/ShoulderIk/README.md" unreal_solver _sik_unreal_snippet)
sik_snippet_hoist_includes(_sik_unreal_snippet _sik_unreal_includes)
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/snippet_unreal_solver.cpp"
     "// Generated from ShoulderIk/README.md, snippet unreal_solver: do not edit.
${_sik_unreal_includes}#include <cmath>
#include <cstdio>
int main() {
${_sik_unreal_snippet}#include \"snippet_epilogue.inc\"
return 0;
}
")
add_executable(unreal_snippet_test ShoulderIk/Source/ShoulderIk/Private/ShoulderIkSolver.cpp
               "${CMAKE_CURRENT_BINARY_DIR}/snippet_unreal_solver.cpp")
target_include_directories(unreal_snippet_test PRIVATE ShoulderIk/Source/ShoulderIk/Public stub)
target_compile_options(unreal_snippet_test PRIVATE -Wall -Wextra -Werror -Wno-unused-variable -Wno-unused-but-set-variable)
target_link_libraries(unreal_snippet_test PRIVATE shoulder_ik::shoulder_ik)
add_test(NAME unreal_readme_snippet COMMAND unreal_snippet_test)
set_tests_properties(unreal_readme_snippet PROPERTIES PASS_REGULAR_EXPRESSION "unreal snippet: the humerus within")
