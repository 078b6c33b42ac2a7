# The C# bindings' tests on Mono: compiled with mcs, run with mono against the
# library found by find_package(shoulder_ik). In Tests~, which Unity never
# imports: none of this compiles into a Unity project.
cmake_minimum_required(VERSION 3.16)
project(shoulder_ik_csharp LANGUAGES C)
find_package(shoulder_ik 0.2 CONFIG REQUIRED)
find_program(MCS_EXECUTABLE mcs REQUIRED)
find_program(MONO_EXECUTABLE mono REQUIRED)
set(TEST_EXE "${CMAKE_CURRENT_BINARY_DIR}/ShoulderIkTests.exe")
add_custom_command(
    OUTPUT "${TEST_EXE}"
    COMMAND "${MCS_EXECUTABLE}" -langversion:7.2 -warnaserror+ -out:${TEST_EXE}
            "${CMAKE_CURRENT_SOURCE_DIR}/../Runtime/ShoulderIk.cs"
            "${CMAKE_CURRENT_SOURCE_DIR}/ShoulderIkTests.cs"
    DEPENDS ../Runtime/ShoulderIk.cs ShoulderIkTests.cs
    COMMENT "mcs ShoulderIkTests.exe")
# The Unity component against a stand-in for the UnityEngine types it uses.
set(COMPONENT_EXE "${CMAKE_CURRENT_BINARY_DIR}/ShoulderIkShouldersTests.exe")
add_custom_command(
    OUTPUT "${COMPONENT_EXE}"
    COMMAND "${MCS_EXECUTABLE}" -langversion:7.2 -warnaserror+ -out:${COMPONENT_EXE}
            "${CMAKE_CURRENT_SOURCE_DIR}/../Runtime/ShoulderIk.cs"
            "${CMAKE_CURRENT_SOURCE_DIR}/../Unity/ShoulderIkShoulders.cs"
            "${CMAKE_CURRENT_SOURCE_DIR}/../Unity/UnityConversions.cs"
            "${CMAKE_CURRENT_SOURCE_DIR}/../Unity/UnityRigs.cs"
            "${CMAKE_CURRENT_SOURCE_DIR}/UnityEngineStandIn.cs"
            "${CMAKE_CURRENT_SOURCE_DIR}/TestSupport.cs"
            "${CMAKE_CURRENT_SOURCE_DIR}/ShoulderIkShouldersTests.cs"
    DEPENDS ../Runtime/ShoulderIk.cs ../Unity/ShoulderIkShoulders.cs ../Unity/UnityConversions.cs
            ../Unity/UnityRigs.cs UnityEngineStandIn.cs TestSupport.cs ShoulderIkShouldersTests.cs
    COMMENT "mcs ShoulderIkShouldersTests.exe")
# The Animation Rigging constraint against stand-ins for the package's types,
# beside a twin character that wears the component.
set(CONSTRAINT_EXE "${CMAKE_CURRENT_BINARY_DIR}/ShoulderIkConstraintTests.exe")
add_custom_command(
    OUTPUT "${CONSTRAINT_EXE}"
    COMMAND "${MCS_EXECUTABLE}" -langversion:7.2 -warnaserror+ -out:${CONSTRAINT_EXE}
            "${CMAKE_CURRENT_SOURCE_DIR}/../Runtime/ShoulderIk.cs"
            "${CMAKE_CURRENT_SOURCE_DIR}/../Unity/ShoulderIkShoulders.cs"
            "${CMAKE_CURRENT_SOURCE_DIR}/../Unity/UnityConversions.cs"
            "${CMAKE_CURRENT_SOURCE_DIR}/../Unity/UnityRigs.cs"
            "${CMAKE_CURRENT_SOURCE_DIR}/../AnimationRigging/ShoulderIkConstraint.cs"
            "${CMAKE_CURRENT_SOURCE_DIR}/UnityEngineStandIn.cs"
            "${CMAKE_CURRENT_SOURCE_DIR}/AnimationRiggingStandIn.cs"
            "${CMAKE_CURRENT_SOURCE_DIR}/TestSupport.cs"
            "${CMAKE_CURRENT_SOURCE_DIR}/ShoulderIkConstraintTests.cs"
    DEPENDS ../Runtime/ShoulderIk.cs ../Unity/ShoulderIkShoulders.cs ../Unity/UnityConversions.cs
            ../Unity/UnityRigs.cs ../AnimationRigging/ShoulderIkConstraint.cs UnityEngineStandIn.cs
            AnimationRiggingStandIn.cs TestSupport.cs ShoulderIkConstraintTests.cs
    COMMENT "mcs ShoulderIkConstraintTests.exe")
# The conformance vectors through the bindings.
set(CONFORMANCE_EXE "${CMAKE_CURRENT_BINARY_DIR}/ConformanceRunner.exe")
add_custom_command(
    OUTPUT "${CONFORMANCE_EXE}"
    COMMAND "${MCS_EXECUTABLE}" -langversion:7.2 -warnaserror+ -out:${CONFORMANCE_EXE}
            "${CMAKE_CURRENT_SOURCE_DIR}/../Runtime/ShoulderIk.cs"
            "${CMAKE_CURRENT_SOURCE_DIR}/ConformanceRunner.cs"
    DEPENDS ../Runtime/ShoulderIk.cs ConformanceRunner.cs
    COMMENT "mcs ConformanceRunner.exe")
add_custom_target(csharp_tests ALL DEPENDS "${TEST_EXE}" "${COMPONENT_EXE}" "${CONSTRAINT_EXE}" "${CONFORMANCE_EXE}")
enable_testing()
add_test(NAME csharp_mono
         COMMAND "${CMAKE_COMMAND}" -E env "LD_LIBRARY_PATH=$<TARGET_FILE_DIR:shoulder_ik::shoulder_ik>"
                 "${MONO_EXECUTABLE}" --debug "${TEST_EXE}" "${CMAKE_CURRENT_SOURCE_DIR}/../../../data/ludewig2009.csv")
set_tests_properties(csharp_mono PROPERTIES PASS_REGULAR_EXPRESSION "csharp: [0-9]+ checks, 0 failed")
add_test(NAME unity_component
         COMMAND "${CMAKE_COMMAND}" -E env "LD_LIBRARY_PATH=$<TARGET_FILE_DIR:shoulder_ik::shoulder_ik>"
                 "${MONO_EXECUTABLE}" --debug "${COMPONENT_EXE}")
set_tests_properties(unity_component PROPERTIES PASS_REGULAR_EXPRESSION "unity component: [0-9]+ checks, 0 failed")
add_test(NAME unity_animation_rigging
         COMMAND "${CMAKE_COMMAND}" -E env "LD_LIBRARY_PATH=$<TARGET_FILE_DIR:shoulder_ik::shoulder_ik>"
                 "${MONO_EXECUTABLE}" --debug "${CONSTRAINT_EXE}")
set_tests_properties(unity_animation_rigging PROPERTIES PASS_REGULAR_EXPRESSION "animation rigging constraint: [0-9]+ checks, 0 failed")
add_test(NAME csharp_conformance
         COMMAND "${CMAKE_COMMAND}" -E env "LD_LIBRARY_PATH=$<TARGET_FILE_DIR:shoulder_ik::shoulder_ik>"
                 "${MONO_EXECUTABLE}" --debug "${CONFORMANCE_EXE}" "${CMAKE_CURRENT_SOURCE_DIR}/../../../conformance/vectors.csv")
set_tests_properties(csharp_conformance PROPERTIES PASS_REGULAR_EXPRESSION "csharp conformance: [0-9]+ cases, 0 failed")
