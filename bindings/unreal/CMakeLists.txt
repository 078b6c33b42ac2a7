# Checks of the Unreal module sample without the engine: the wrapper compiles
# and runs against stub UE types; the Build.cs rules compile against a stub UBT.
cmake_minimum_required(VERSION 3.16)
project(shoulder_ik_unreal LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(shoulder_ik 0.2 CONFIG REQUIRED)
add_executable(unreal_wrapper_test ShoulderIk/Private/ShoulderIkSolver.cpp stub/test_unreal_wrapper.cpp)
target_include_directories(unreal_wrapper_test PRIVATE ShoulderIk/Public stub)
target_compile_options(unreal_wrapper_test PRIVATE -Wall -Wextra -Werror)
target_link_libraries(unreal_wrapper_test PRIVATE shoulder_ik::shoulder_ik)
enable_testing()
add_test(NAME unreal_wrapper COMMAND unreal_wrapper_test)
find_program(MCS_EXECUTABLE mcs)
if(MCS_EXECUTABLE)
    add_test(NAME unreal_build_rules
             COMMAND "${MCS_EXECUTABLE}" -warnaserror+ -target:library -out:${CMAKE_CURRENT_BINARY_DIR}/rules.dll
                     "${CMAKE_CURRENT_SOURCE_DIR}/stub/UnrealBuildToolStub.cs"
                     "${CMAKE_CURRENT_SOURCE_DIR}/ShoulderIk/ShoulderIk.Build.cs")
endif()
