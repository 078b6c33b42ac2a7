# Builds the Rust library with cargo and packages it for C and C++ consumers:
#   cmake -S . -B build && cmake --build build && cmake --install build --prefix PREFIX
# Cross builds take a toolchain file from cmake/toolchains/ (Windows x86-64 by
# mingw-w64, Linux ARM64), which names the Rust target; .ci/build-platforms.sh
# builds them all.
# Consumers then use find_package(shoulder_ik CONFIG) with the imported targets
# shoulder_ik::shoulder_ik (shared) and shoulder_ik::shoulder_ik_static, from
# PREFIX or straight from the build tree (shoulder_ik_DIR=build), or pkg-config
# (PREFIX/lib/pkgconfig/shoulder_ik.pc).
cmake_minimum_required(VERSION 3.16)

# The version has one source, Cargo.toml.
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.toml" _sik_cargo_toml)
string(REGEX MATCH "\nversion = \"([0-9]+)\\.([0-9]+)\\.([0-9]+)\"" _sik_version_line "${_sik_cargo_toml}")
if(NOT _sik_version_line)
    message(FATAL_ERROR "no version found in Cargo.toml")
endif()
project(shoulder_ik VERSION "${CMAKE_MATCH_1}.${CMAKE_MATCH_2}.${CMAKE_MATCH_3}" LANGUAGES C)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The Rust target: the host's, or the one a toolchain file names. A target
# whose standard library the toolchain lacks is built with -Zbuild-std
# (Debian's rustc-web, cargo-web and rust-web-src; RUSTC_BOOTSTRAP=1).
set(SIK_RUST_TARGET "" CACHE STRING "Rust target triple (empty: the host's)")
option(SIK_BUILD_STD "Build Rust's standard library for SIK_RUST_TARGET from source" OFF)
set(SIK_RUSTC "" CACHE FILEPATH "rustc for the build (empty: the one cargo finds)")
if(SIK_BUILD_STD)
    find_program(CARGO_EXECUTABLE cargo PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
else()
    find_program(CARGO_EXECUTABLE cargo HINTS "$ENV{HOME}/.cargo/bin" REQUIRED)
endif()
set(SIK_CARGO_ENV "")
set(SIK_CARGO_FLAGS "")
if(SIK_RUSTC)
    list(APPEND SIK_CARGO_ENV "RUSTC=${SIK_RUSTC}")
endif()
if(SIK_RUST_TARGET)
    string(TOUPPER "${SIK_RUST_TARGET}" _sik_target_upper)
    string(REPLACE "-" "_" _sik_target_upper "${_sik_target_upper}")
    list(APPEND SIK_CARGO_ENV "CARGO_TARGET_${_sik_target_upper}_LINKER=${CMAKE_C_COMPILER}")
    list(APPEND SIK_CARGO_FLAGS --target "${SIK_RUST_TARGET}")
endif()
if(SIK_BUILD_STD)
    list(APPEND SIK_CARGO_ENV RUSTC_BOOTSTRAP=1)
    list(APPEND SIK_CARGO_FLAGS -Zbuild-std=std)
endif()

# The ABI version: the major version from 1.0 on, 0.<minor> before (build.rs
# gives the library the same SONAME).
if(PROJECT_VERSION_MAJOR EQUAL 0)
    set(SIK_ABI_VERSION "0.${PROJECT_VERSION_MINOR}")
    set(SIK_VERSION_COMPATIBILITY SameMinorVersion)
else()
    set(SIK_ABI_VERSION "${PROJECT_VERSION_MAJOR}")
    set(SIK_VERSION_COMPATIBILITY SameMajorVersion)
endif()
set(SIK_CARGO_TARGET_DIR "${CMAKE_CURRENT_BINARY_DIR}/cargo")
if(SIK_RUST_TARGET)
    set(SIK_CARGO_OUT "${SIK_CARGO_TARGET_DIR}/${SIK_RUST_TARGET}/release")
else()
    set(SIK_CARGO_OUT "${SIK_CARGO_TARGET_DIR}/release")
endif()
set(SIK_LIB_DIR "${CMAKE_CURRENT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(SIK_BIN_DIR "${CMAKE_CURRENT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(SIK_INCLUDE_DIR "${CMAKE_CURRENT_BINARY_DIR}/${CMAKE_INSTALL_INCLUDEDIR}")

# File names per platform. ELF: libshoulder_ik.so.<version> with its SONAME
# link; Windows: shoulder_ik.dll in bin/, its import libraries in lib/ (GNU
# libshoulder_ik.dll.a from the linker, MSVC-style shoulder_ik.lib made by
# llvm-dlltool from a .def of the header's exports, when llvm-dlltool exists).
# What a static link needs besides the C runtime: rustc --print native-static-libs.
if(WIN32)
    set(SIK_PLATFORM windows)
    set(SIK_SHARED_FILE "shoulder_ik.dll")
    set(SIK_SONAME "shoulder_ik.dll")
    set(SIK_SHARED_DIR "${SIK_BIN_DIR}")
    set(SIK_SHARED_INSTALL_DIR "${CMAKE_INSTALL_BINDIR}")
    set(SIK_STATIC_LIBS "kernel32;ntdll;userenv;ws2_32;dbghelp")
elseif(APPLE)
    message(FATAL_ERROR "macOS and iOS builds are not set up here: README, \"Platforms\"")
else()
    set(SIK_PLATFORM elf)
    set(SIK_SONAME "libshoulder_ik.so.${SIK_ABI_VERSION}")
    set(SIK_SHARED_FILE "libshoulder_ik.so.${PROJECT_VERSION}")
    set(SIK_SHARED_DIR "${SIK_LIB_DIR}")
    set(SIK_SHARED_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}")
    set(SIK_STATIC_LIBS "gcc_s;util;rt;pthread;m;dl")
endif()

file(GLOB_RECURSE SIK_RUST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.rs")
set(SIK_PLATFORM_OUTPUTS "")
set(SIK_PLATFORM_COMMANDS "")
if(SIK_PLATFORM STREQUAL "windows")
    # The .def lists the header's functions: the DLL's whole export table.
    file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/include/shoulder_ik.h" _sik_decls REGEX "^[A-Za-z].*[ *]sik_[a-z0-9_]+\\(")
    set(_sik_def "LIBRARY shoulder_ik.dll\nEXPORTS\n")
    foreach(_sik_line IN LISTS _sik_decls)
        string(REGEX MATCH "sik_[a-z0-9_]+\\(" _sik_name "${_sik_line}")
        string(REPLACE "(" "" _sik_name "${_sik_name}")
        string(APPEND _sik_def "    ${_sik_name}\n")
    endforeach()
    file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/shoulder_ik.def" "${_sik_def}")
    list(APPEND SIK_PLATFORM_OUTPUTS "${SIK_LIB_DIR}/libshoulder_ik.dll.a")
    list(APPEND SIK_PLATFORM_COMMANDS
        COMMAND "${CMAKE_COMMAND}" -E copy "${SIK_CARGO_OUT}/shoulder_ik.dll" "${SIK_BIN_DIR}/shoulder_ik.dll"
        COMMAND "${CMAKE_COMMAND}" -E copy "${SIK_CARGO_OUT}/libshoulder_ik.dll.a" "${SIK_LIB_DIR}/libshoulder_ik.dll.a"
        COMMAND "${CMAKE_COMMAND}" -E copy "${CMAKE_CURRENT_BINARY_DIR}/shoulder_ik.def" "${SIK_LIB_DIR}/shoulder_ik.def")
    find_program(SIK_DLLTOOL NAMES llvm-dlltool llvm-dlltool-16 llvm-dlltool-15 llvm-dlltool-14)
    if(SIK_DLLTOOL)
        list(APPEND SIK_PLATFORM_OUTPUTS "${SIK_LIB_DIR}/shoulder_ik.lib")
        list(APPEND SIK_PLATFORM_COMMANDS
            COMMAND "${SIK_DLLTOOL}" -m i386:x86-64 -d "${CMAKE_CURRENT_BINARY_DIR}/shoulder_ik.def"
                    -D shoulder_ik.dll -l "${SIK_LIB_DIR}/shoulder_ik.lib")
    endif()
else()
    list(APPEND SIK_PLATFORM_COMMANDS
        COMMAND "${CMAKE_COMMAND}" -E copy "${SIK_CARGO_OUT}/libshoulder_ik.so" "${SIK_LIB_DIR}/${SIK_SHARED_FILE}"
        COMMAND "${CMAKE_COMMAND}" -E create_symlink "${SIK_SHARED_FILE}" "${SIK_LIB_DIR}/${SIK_SONAME}"
        COMMAND "${CMAKE_COMMAND}" -E create_symlink "${SIK_SONAME}" "${SIK_LIB_DIR}/libshoulder_ik.so")
endif()
add_custom_command(
    OUTPUT "${SIK_SHARED_DIR}/${SIK_SHARED_FILE}" "${SIK_LIB_DIR}/libshoulder_ik.a" ${SIK_PLATFORM_OUTPUTS}
           "${SIK_INCLUDE_DIR}/shoulder_ik.h" "${SIK_INCLUDE_DIR}/shoulder_ik.hpp"
    COMMAND "${CMAKE_COMMAND}" -E env ${SIK_CARGO_ENV}
            "${CARGO_EXECUTABLE}" build --release --lib --locked ${SIK_CARGO_FLAGS}
            --manifest-path "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.toml"
            --target-dir "${SIK_CARGO_TARGET_DIR}"
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${SIK_LIB_DIR}" "${SIK_BIN_DIR}" "${SIK_INCLUDE_DIR}"
    ${SIK_PLATFORM_COMMANDS}
    COMMAND "${CMAKE_COMMAND}" -E copy "${SIK_CARGO_OUT}/libshoulder_ik.a" "${SIK_LIB_DIR}/libshoulder_ik.a"
    COMMAND "${CMAKE_COMMAND}" -E copy "${CMAKE_CURRENT_SOURCE_DIR}/include/shoulder_ik.h"
            "${CMAKE_CURRENT_SOURCE_DIR}/include/shoulder_ik.hpp" "${SIK_INCLUDE_DIR}"
    DEPENDS ${SIK_RUST_SOURCES}
            "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.toml" "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.lock"
            "${CMAKE_CURRENT_SOURCE_DIR}/build.rs" "${CMAKE_CURRENT_SOURCE_DIR}/data/ludewig2009.csv"
            "${CMAKE_CURRENT_SOURCE_DIR}/include/shoulder_ik.h" "${CMAKE_CURRENT_SOURCE_DIR}/include/shoulder_ik.hpp"
    WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
    COMMENT "cargo build --release (shoulder-ik ${PROJECT_VERSION})"
    VERBATIM)
add_custom_target(shoulder_ik_cargo ALL DEPENDS "${SIK_SHARED_DIR}/${SIK_SHARED_FILE}")

# Package configuration: one template, for the build tree and for the install tree.
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/shoulder_ikConfigVersion.cmake"
    VERSION "${PROJECT_VERSION}" COMPATIBILITY ${SIK_VERSION_COMPATIBILITY})
set(SIK_CONFIG_LIB_DIR "${SIK_LIB_DIR}")
set(SIK_CONFIG_SHARED_DIR "${SIK_SHARED_DIR}")
set(SIK_CONFIG_INCLUDE_DIR "${SIK_INCLUDE_DIR}")
configure_package_config_file(cmake/shoulder_ikConfig.cmake.in
    "${CMAKE_CURRENT_BINARY_DIR}/shoulder_ikConfig.cmake"
    INSTALL_DESTINATION "${CMAKE_CURRENT_BINARY_DIR}"
    INSTALL_PREFIX "${CMAKE_CURRENT_BINARY_DIR}"
    PATH_VARS SIK_CONFIG_LIB_DIR SIK_CONFIG_SHARED_DIR SIK_CONFIG_INCLUDE_DIR)
set(SIK_CONFIG_LIB_DIR "${CMAKE_INSTALL_LIBDIR}")
set(SIK_CONFIG_SHARED_DIR "${SIK_SHARED_INSTALL_DIR}")
set(SIK_CONFIG_INCLUDE_DIR "${CMAKE_INSTALL_INCLUDEDIR}")
set(SIK_CMAKE_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/shoulder_ik")
configure_package_config_file(cmake/shoulder_ikConfig.cmake.in
    "${CMAKE_CURRENT_BINARY_DIR}/install/shoulder_ikConfig.cmake"
    INSTALL_DESTINATION "${SIK_CMAKE_INSTALL_DIR}"
    PATH_VARS SIK_CONFIG_LIB_DIR SIK_CONFIG_SHARED_DIR SIK_CONFIG_INCLUDE_DIR)

file(RELATIVE_PATH SIK_PC_TO_PREFIX "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
string(REPLACE ";" " -l" SIK_PC_LIBS_PRIVATE "-l${SIK_STATIC_LIBS}")
configure_file(cmake/shoulder_ik.pc.in "${CMAKE_CURRENT_BINARY_DIR}/shoulder_ik.pc" @ONLY)

install(FILES "${SIK_SHARED_DIR}/${SIK_SHARED_FILE}" DESTINATION "${SIK_SHARED_INSTALL_DIR}"
        PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
if(SIK_PLATFORM STREQUAL "windows")
    install(FILES "${SIK_LIB_DIR}/shoulder_ik.def" ${SIK_PLATFORM_OUTPUTS}
                  "${SIK_LIB_DIR}/libshoulder_ik.a" DESTINATION "${CMAKE_INSTALL_LIBDIR}")
else()
    install(FILES "${SIK_LIB_DIR}/${SIK_SONAME}" "${SIK_LIB_DIR}/libshoulder_ik.so"
                  "${SIK_LIB_DIR}/libshoulder_ik.a" DESTINATION "${CMAKE_INSTALL_LIBDIR}")
endif()
install(FILES include/shoulder_ik.h include/shoulder_ik.hpp DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/install/shoulder_ikConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/shoulder_ikConfigVersion.cmake"
        DESTINATION "${SIK_CMAKE_INSTALL_DIR}")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/shoulder_ik.pc" DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
