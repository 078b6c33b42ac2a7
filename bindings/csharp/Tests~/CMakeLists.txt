# The C# bindings' tests on Mono: compiled with mcs, run with mono against the
# library found by find_package(shoulder_ik). In Tests~, which Unity never
# imports: none of this compiles into a Unity project.
cmake_minimum_required(VERSION 3.16)
project(shoulder_ik_csharp LANGUAGES C)
find_package(shoulder_ik 0.2 CONFIG REQUIRED)
find_program(MCS_EXECUTABLE mcs REQUIRED)
find_program(MONO_EXECUTABLE mono REQUIRED)
enable_testing()

# sik_mono_test(NAME PASS_REGEX [FLAGS flag...] [ARGS arg...] SOURCES file...):
# NAME.exe compiled by mcs (warnings are errors) from SOURCES (relative to
# this folder, or absolute), and a test NAME that runs it on mono against the
# library and passes when its output matches PASS_REGEX.
set(_sik_mono_targets "")
function(sik_mono_test name pass)
    cmake_parse_arguments(MONO "" "" "FLAGS;ARGS;SOURCES" ${ARGN})
    set(exe "${CMAKE_CURRENT_BINARY_DIR}/${name}.exe")
    set(sources "")
    foreach(source IN LISTS MONO_SOURCES)
        get_filename_component(source "${source}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
        list(APPEND sources "${source}")
    endforeach()
    add_custom_command(
        OUTPUT "${exe}"
        COMMAND "${MCS_EXECUTABLE}" -langversion:7.2 -warnaserror+ ${MONO_FLAGS} -out:${exe} ${sources}
        DEPENDS ${sources}
        COMMENT "mcs ${name}.exe")
    add_custom_target(${name}_exe ALL DEPENDS "${exe}")
    add_test(NAME ${name}
             COMMAND "${CMAKE_COMMAND}" -E env "LD_LIBRARY_PATH=$<TARGET_FILE_DIR:shoulder_ik::shoulder_ik>"
                     "${MONO_EXECUTABLE}" --debug "${exe}" ${MONO_ARGS})
    set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "${pass}")
endfunction()

# What the Unity component's programs compile against: the bindings, the
# component and a stand-in for the UnityEngine types it uses.
set(UNITY_SOURCES ../Runtime/ShoulderIk.cs ../Unity/ShoulderIkShoulders.cs ../Unity/UnityConversions.cs
    ../Unity/UnityRigs.cs UnityEngineStandIn.cs TestSupport.cs)

# The bindings against the built library.
sik_mono_test(csharp_mono "csharp: [0-9]+ checks, 0 failed"
    ARGS "${CMAKE_CURRENT_SOURCE_DIR}/../../../data/ludewig2009.csv"
    SOURCES ../Runtime/ShoulderIk.cs ShoulderIkTests.cs)
# The Unity component on a stand-in humanoid.
sik_mono_test(unity_component "unity component: [0-9]+ checks, 0 failed"
    SOURCES ${UNITY_SOURCES} ShoulderIkShouldersTests.cs)
# The Animation Rigging constraint against stand-ins for the package's types,
# beside a twin character that wears the component.
sik_mono_test(unity_animation_rigging "animation rigging constraint: [0-9]+ checks, 0 failed"
    SOURCES ${UNITY_SOURCES} ../AnimationRigging/ShoulderIkConstraint.cs AnimationRiggingStandIn.cs
            ShoulderIkConstraintTests.cs)
# The conformance vectors through the bindings.
sik_mono_test(csharp_conformance "csharp conformance: [0-9]+ cases, 0 failed"
    ARGS "${CMAKE_CURRENT_SOURCE_DIR}/../../../conformance/vectors.csv"
    SOURCES ../Runtime/ShoulderIk.cs ConformanceRunner.cs)

# The documentation's C# snippets, read at configure time.
include("${CMAKE_CURRENT_SOURCE_DIR}/../../../ffi_tests/snippets/snippet_text.cmake")
# The README's: its block inside Main, compiled against the bindings (but for
# its unused variable's warning) and run.
sik_snippet_text("${CMAKE_CURRENT_SOURCE_DIR}/../../../README.md" ten_lines_csharp SNIPPET_BODY)
set(SNIPPET_SOURCE "${CMAKE_CURRENT_BINARY_DIR}/SnippetTenLines.cs")
file(WRITE "${SNIPPET_SOURCE}" "// Generated from README.md, snippet ten_lines_csharp: do not edit.
static class SnippetTenLines
{
    static int Main()
    {
${SNIPPET_BODY}
        System.Console.WriteLine(\"csharp snippet: ran\");
        return 0;
    }
}
")
sik_mono_test(csharp_snippet_ten_lines "csharp snippet: ran"
    FLAGS -nowarn:219
    SOURCES ../Runtime/ShoulderIk.cs "${SNIPPET_SOURCE}")
# The package README's script (MyRightShoulder) against the stand-ins, beside
# a twin wearing the component.
sik_snippet_text("${CMAKE_CURRENT_SOURCE_DIR}/../README.md" unity_script UNITY_SCRIPT_BODY)
set(UNITY_SCRIPT_SOURCE "${CMAKE_CURRENT_BINARY_DIR}/MyRightShoulder.cs")
file(WRITE "${UNITY_SCRIPT_SOURCE}" "// Generated from bindings/csharp/README.md, snippet unity_script: do not edit.\n${UNITY_SCRIPT_BODY}")
sik_mono_test(unity_script_snippet "unity script snippet: [0-9]+ checks, 0 failed"
    SOURCES ${UNITY_SOURCES} "${UNITY_SCRIPT_SOURCE}" SnippetUnityScriptTests.cs)
