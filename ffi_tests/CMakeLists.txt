# C conformance tests of the shoulder-ik C API, run by ctest.
# Finds the library like any consumer: find_package(shoulder_ik CONFIG), from an
# install prefix (CMAKE_PREFIX_PATH) or a build tree (shoulder_ik_DIR).
#   SIK_SANITIZE=ON  builds everything with AddressSanitizer + UBSan.
#   SIK_VALGRIND=ON  runs every test executable under valgrind memcheck.
# Cross builds (a toolchain file from ../cmake/toolchains/, a prefix that
# build-platforms.sh installed) run every test under the toolchain's
# emulator: Wine for Windows, qemu-aarch64 for Linux ARM64.
cmake_minimum_required(VERSION 3.16)
project(shoulder_ik_ffi_tests LANGUAGES C CXX)

option(SIK_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(SIK_VALGRIND "Run the tests under valgrind memcheck" OFF)
option(SIK_TEST_PKGCONFIG "Also link a test through pkg-config" ON)

find_package(shoulder_ik 0.2 CONFIG REQUIRED)
find_package(Threads REQUIRED)
if(CMAKE_CROSSCOMPILING)
    # GLM is header-only, but its package points at the host's /usr/include,
    # which a cross compiler must not search: its headers alone, staged.
    find_path(SIK_GLM_HEADERS glm/glm.hpp PATHS /usr/include NO_CMAKE_FIND_ROOT_PATH REQUIRED)
    set(_sik_glm_stage "${CMAKE_CURRENT_BINARY_DIR}/glm-include")
    file(MAKE_DIRECTORY "${_sik_glm_stage}")
    file(CREATE_LINK "${SIK_GLM_HEADERS}/glm" "${_sik_glm_stage}/glm" SYMBOLIC)
    add_library(glm::glm INTERFACE IMPORTED)
    set_target_properties(glm::glm PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_sik_glm_stage}")
else()
    find_package(glm CONFIG REQUIRED)
endif()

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
    target_link_libraries(${name} PRIVATE ${SIK_LIBRARY} Threads::Threads)
    if(NOT WIN32)
        target_link_libraries(${name} PRIVATE m)
    else()
        # One executable that runs on its own: no libgcc or winpthread DLLs to find.
        target_link_options(${name} PRIVATE -static-libgcc -static-libstdc++ -static)
    endif()
    if(SIK_TEST_LAUNCHER)
        add_test(NAME ${name} COMMAND ${SIK_TEST_LAUNCHER} $<TARGET_FILE:${name}> ${SIK_ARGS})
    else()
        # By target name, so that a cross build's emulator runs it.
        add_test(NAME ${name} COMMAND ${name} ${SIK_ARGS})
    endif()
    if(WIN32 AND CMAKE_CROSSCOMPILING)
        set_tests_properties(${name} PROPERTIES ENVIRONMENT "WINEDEBUG=-all")
    endif()
endfunction()

if(WIN32)
    # Windows finds a DLL next to the executable: copy it there.
    get_target_property(_sik_dll shoulder_ik::shoulder_ik IMPORTED_LOCATION)
    file(COPY "${_sik_dll}" DESTINATION "${CMAKE_CURRENT_BINARY_DIR}")
    if(CMAKE_CROSSCOMPILING_EMULATOR MATCHES "wine")
        # Test-only, never shipped: Wine 8 lacks bcryptprimitives.dll, whose
        # ProcessPrng Rust's standard library imports (Windows 10 and later
        # have it). This stand-in forwards to RtlGenRandom.
        add_library(bcryptprimitives SHARED wine/bcryptprimitives.c)
        set_target_properties(bcryptprimitives PROPERTIES PREFIX "" OUTPUT_NAME bcryptprimitives)
        target_link_options(bcryptprimitives PRIVATE -static-libgcc)
    endif()
endif()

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
# The conformance vectors (conformance/README.md): every case within its tolerance, every status equal.
sik_test(sik_conformance sik_conformance.c ARGS "${CMAKE_CURRENT_SOURCE_DIR}/../conformance/vectors.csv")
set_tests_properties(sik_conformance PROPERTIES PASS_REGULAR_EXPRESSION "sik_conformance: [0-9]+ cases, 0 failed, 0 malformed")
if(NOT SIK_VALGRIND AND NOT SIK_SANITIZE AND NOT WIN32)
    # Interposes malloc (ELF symbol interposition), which the sanitizers and
    # valgrind do themselves.
    sik_test(allocation test_alloc.c)
endif()
sik_test(static_link test_static.c LIBRARY shoulder_ik::shoulder_ik_static)
sik_test(cpp_wrapper test_cpp_wrapper.cpp)
target_link_libraries(cpp_wrapper PRIVATE glm::glm)
# The README's and the rigging guide's C and C++ snippets, compiled and run.
include(snippets/readme_snippets.cmake)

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
    # The binutils of the target, as CMake found them for its compiler
    # (aarch64-linux-gnu-nm, x86_64-w64-mingw32-objdump, or the host's).
    if(WIN32)
        set(_sik_format pe)
    else()
        set(_sik_format elf)
    endif()
    add_test(NAME exported_symbols
             COMMAND "${CMAKE_COMMAND}" -E env NM=${CMAKE_NM} READELF=${CMAKE_READELF}
                     OBJDUMP=${CMAKE_OBJDUMP}
                     sh "${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.sh"
                     $<TARGET_FILE:shoulder_ik::shoulder_ik> "${SIK_SONAME}"
                     "${CMAKE_CURRENT_SOURCE_DIR}/../include/shoulder_ik.h" ${_sik_format})
endif()
