# Builds the Rust library with cargo and packages it for C and C++ consumers:
#   cmake -S . -B build && cmake --build build && cmake --install build --prefix PREFIX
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

find_program(CARGO_EXECUTABLE cargo HINTS "$ENV{HOME}/.cargo/bin" REQUIRED)

# The ABI version: the major version from 1.0 on, 0.<minor> before (build.rs
# gives the library the same SONAME).
if(PROJECT_VERSION_MAJOR EQUAL 0)
    set(SIK_ABI_VERSION "0.${PROJECT_VERSION_MINOR}")
    set(SIK_VERSION_COMPATIBILITY SameMinorVersion)
else()
    set(SIK_ABI_VERSION "${PROJECT_VERSION_MAJOR}")
    set(SIK_VERSION_COMPATIBILITY SameMajorVersion)
endif()
set(SIK_SONAME "libshoulder_ik.so.${SIK_ABI_VERSION}")
set(SIK_SHARED_FILE "libshoulder_ik.so.${PROJECT_VERSION}")
set(SIK_CARGO_TARGET_DIR "${CMAKE_CURRENT_BINARY_DIR}/cargo")
set(SIK_CARGO_OUT "${SIK_CARGO_TARGET_DIR}/release")
set(SIK_LIB_DIR "${CMAKE_CURRENT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(SIK_INCLUDE_DIR "${CMAKE_CURRENT_BINARY_DIR}/${CMAKE_INSTALL_INCLUDEDIR}")
# What a static link of a Rust library needs besides libc (rustc --print native-static-libs).
set(SIK_STATIC_LIBS "gcc_s;util;rt;pthread;m;dl")

file(GLOB_RECURSE SIK_RUST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.rs")
add_custom_command(
    OUTPUT "${SIK_LIB_DIR}/${SIK_SHARED_FILE}" "${SIK_LIB_DIR}/libshoulder_ik.a"
           "${SIK_INCLUDE_DIR}/shoulder_ik.h" "${SIK_INCLUDE_DIR}/shoulder_ik.hpp"
    COMMAND "${CARGO_EXECUTABLE}" build --release --lib --locked
            --manifest-path "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.toml"
            --target-dir "${SIK_CARGO_TARGET_DIR}"
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${SIK_LIB_DIR}" "${SIK_INCLUDE_DIR}"
    COMMAND "${CMAKE_COMMAND}" -E copy "${SIK_CARGO_OUT}/libshoulder_ik.so" "${SIK_LIB_DIR}/${SIK_SHARED_FILE}"
    COMMAND "${CMAKE_COMMAND}" -E create_symlink "${SIK_SHARED_FILE}" "${SIK_LIB_DIR}/${SIK_SONAME}"
    COMMAND "${CMAKE_COMMAND}" -E create_symlink "${SIK_SONAME}" "${SIK_LIB_DIR}/libshoulder_ik.so"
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
add_custom_target(shoulder_ik_cargo ALL DEPENDS "${SIK_LIB_DIR}/${SIK_SHARED_FILE}")

# Package configuration: one template, for the build tree and for the install tree.
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/shoulder_ikConfigVersion.cmake"
    VERSION "${PROJECT_VERSION}" COMPATIBILITY ${SIK_VERSION_COMPATIBILITY})
set(SIK_CONFIG_LIB_DIR "${SIK_LIB_DIR}")
set(SIK_CONFIG_INCLUDE_DIR "${SIK_INCLUDE_DIR}")
configure_package_config_file(cmake/shoulder_ikConfig.cmake.in
    "${CMAKE_CURRENT_BINARY_DIR}/shoulder_ikConfig.cmake"
    INSTALL_DESTINATION "${CMAKE_CURRENT_BINARY_DIR}"
    INSTALL_PREFIX "${CMAKE_CURRENT_BINARY_DIR}"
    PATH_VARS SIK_CONFIG_LIB_DIR SIK_CONFIG_INCLUDE_DIR)
set(SIK_CONFIG_LIB_DIR "${CMAKE_INSTALL_LIBDIR}")
set(SIK_CONFIG_INCLUDE_DIR "${CMAKE_INSTALL_INCLUDEDIR}")
set(SIK_CMAKE_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/shoulder_ik")
configure_package_config_file(cmake/shoulder_ikConfig.cmake.in
    "${CMAKE_CURRENT_BINARY_DIR}/install/shoulder_ikConfig.cmake"
    INSTALL_DESTINATION "${SIK_CMAKE_INSTALL_DIR}"
    PATH_VARS SIK_CONFIG_LIB_DIR SIK_CONFIG_INCLUDE_DIR)

file(RELATIVE_PATH SIK_PC_TO_PREFIX "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
string(REPLACE ";" " -l" SIK_PC_LIBS_PRIVATE "-l${SIK_STATIC_LIBS}")
configure_file(cmake/shoulder_ik.pc.in "${CMAKE_CURRENT_BINARY_DIR}/shoulder_ik.pc" @ONLY)

install(FILES "${SIK_LIB_DIR}/${SIK_SHARED_FILE}" DESTINATION "${CMAKE_INSTALL_LIBDIR}"
        PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
install(FILES "${SIK_LIB_DIR}/${SIK_SONAME}" "${SIK_LIB_DIR}/libshoulder_ik.so"
              "${SIK_LIB_DIR}/libshoulder_ik.a" DESTINATION "${CMAKE_INSTALL_LIBDIR}")
install(FILES include/shoulder_ik.h include/shoulder_ik.hpp DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/install/shoulder_ikConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/shoulder_ikConfigVersion.cmake"
        DESTINATION "${SIK_CMAKE_INSTALL_DIR}")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/shoulder_ik.pc" DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
