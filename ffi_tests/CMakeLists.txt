# C conformance tests of the shoulder-ik C API, run by ctest.
# Finds the library like any consumer: find_package(shoulder_ik CONFIG), from an
# install prefix (CMAKE_PREFIX_PATH) or a build tree (shoulder_ik_DIR).
#   SIK_SANITIZE=ON  builds everything with AddressSanitizer + UBSan.
#   SIK_VALGRIND=ON  runs every test executable under valgrind memcheck.
cmake_minimum_required(VERSION 3.16)
project(shoulder_ik_ffi_tests LANGUAGES C CXX)

option(SIK_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(SIK_VALGRIND "Run the tests under valgrind memcheck" OFF)
option(SIK_TEST_PKGCONFIG "Also link a test through pkg-config" ON)

find_package(shoulder_ik 0.2 CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(glm CONFIG REQUIRED)

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
add_compile_options(-Wall -Wextra -Werror -Wpedantic)
if(SIK_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
endif()

set(SIK_TEST_LAUNCHER "")
if(SIK_VALGRIND)
    find_program(VALGRIND_EXECUTABLE valgrind REQUIRED)
    set(SIK_TEST_LAUNCHER "${VALGRIND_EXECUTABLE}" --error-exitcode=99 --leak-check=full
        --show-leak-kinds=definite,indirect,possible --errors-for-leak-kinds=definite,indirect,possible
        --track-origins=yes --quiet)
endif()

set(SIK_DATA_TABLE "${CMAKE_CURRENT_SOURCE_DIR}/../data/ludewig2009.csv")
enable_testing()

# sik_test(NAME SOURCE [LIBRARY target] [ARGS ...])
function(sik_test name source)
    cmake_parse_arguments(SIK "" "LIBRARY" "ARGS" ${ARGN})
    if(NOT SIK_LIBRARY)
        set(SIK_LIBRARY shoulder_ik::shoulder_ik)
    endif()
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE ${SIK_LIBRARY} Threads::Threads m)
    add_test(NAME ${name} COMMAND ${SIK_TEST_LAUNCHER} $<TARGET_FILE:${name}> ${SIK_ARGS})
endfunction()

sik_test(header_c99 test_header_c99.c)
sik_test(header_cxx17 test_header_cxx17.cpp)
sik_test(lifecycle test_lifecycle.c)
sik_test(conformance test_conformance.c ARGS "${SIK_DATA_TABLE}")
sik_test(tables test_tables.c)
sik_test(arm test_arm.c ARGS "${SIK_DATA_TABLE}")
sik_test(threads test_threads.c)
sik_test(batch test_batch.c)
sik_test(null_arguments test_null.c)
sik_test(axes test_axes.c)
sik_test(hardening test_hardening.c)
sik_test(rig test_rig.c)
if(NOT SIK_VALGRIND AND NOT SIK_SANITIZE)
    # Interposes malloc, which the sanitizers and valgrind do themselves.
    sik_test(allocation test_alloc.c)
endif()
sik_test(static_link test_static.c LIBRARY shoulder_ik::shoulder_ik_static)
sik_test(cpp_wrapper test_cpp_wrapper.cpp)
target_link_libraries(cpp_wrapper PRIVATE glm::glm)

if(SIK_TEST_PKGCONFIG)
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(SIK_PC REQUIRED IMPORTED_TARGET shoulder_ik)
    sik_test(pkgconfig_link test_static.c LIBRARY PkgConfig::SIK_PC)
endif()

if(SIK_VALGRIND)
    # Races: helgrind on the 16-thread test (one solver, many readers).
    add_test(NAME threads_helgrind
             COMMAND "${VALGRIND_EXECUTABLE}" --tool=helgrind --error-exitcode=98 --quiet $<TARGET_FILE:threads>)
endif()

if(NOT SIK_VALGRIND AND NOT SIK_SANITIZE)
    get_target_property(SIK_SONAME shoulder_ik::shoulder_ik IMPORTED_SONAME)
    add_test(NAME exported_symbols
             COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.sh"
                     $<TARGET_FILE:shoulder_ik::shoulder_ik> "${SIK_SONAME}"
                     "${CMAKE_CURRENT_SOURCE_DIR}/../include/shoulder_ik.h")
endif()
