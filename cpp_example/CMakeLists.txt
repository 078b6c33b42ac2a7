# The shoulder-ik viewer: C++17 on GLM and GLFW from Debian packages
# (libglm-dev, libglfw3-dev, libstb-dev), linked to the library through
# find_package(shoulder_ik). `bash cpp_example/run.sh` builds and runs it.
cmake_minimum_required(VERSION 3.16)
project(shoulder_viewer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(shoulder_ik 0.2 CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(glfw3 3.3 CONFIG REQUIRED)
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED)
find_library(STB_LIBRARY stb REQUIRED)
find_path(STB_INCLUDE_DIR stb/stb_image_write.h REQUIRED)

add_executable(shoulder_viewer main.cpp)
target_compile_options(shoulder_viewer PRIVATE -Wall -Wextra -Werror)
target_include_directories(shoulder_viewer PRIVATE "${STB_INCLUDE_DIR}")
target_link_libraries(shoulder_viewer PRIVATE shoulder_ik::shoulder_ik glm::glm glfw OpenGL::GL "${STB_LIBRARY}")

add_executable(png_check png_check.cpp)
target_compile_options(png_check PRIVATE -Wall -Wextra -Werror)
target_include_directories(png_check PRIVATE "${STB_INCLUDE_DIR}")
target_link_libraries(png_check PRIVATE "${STB_LIBRARY}")

enable_testing()
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
    # Headless, under a virtual X display with Mesa: renders, writes a PNG, then the PNG is checked.
    add_test(NAME viewer_headless
             COMMAND "${XVFB_RUN}" -a -s "-screen 0 1280x720x24"
                     $<TARGET_FILE:shoulder_viewer> --headless --frames 90 --animation 2
                     --screenshot "${CMAKE_CURRENT_BINARY_DIR}/viewer_test.png")
    set_tests_properties(viewer_headless PROPERTIES FIXTURES_SETUP screenshot
                         PASS_REGULAR_EXPRESSION "wrote .*viewer_test.png")
    add_test(NAME viewer_screenshot_not_blank
             COMMAND png_check "${CMAKE_CURRENT_BINARY_DIR}/viewer_test.png")
    set_tests_properties(viewer_screenshot_not_blank PROPERTIES FIXTURES_REQUIRED screenshot)
    # Every view keeps the whole arm inside its panel: each animation at its
    # highest arm (elevation 120 at 2 s for the sweeps, plane 90 at 2 s for
    # the protraction sweep, elevation 120 at 1.25 s for the circle), in the
    # anatomical and the game-rig view, right and left.
    foreach(view anatomical rig)
        foreach(case "1;121" "2;121" "3;121" "4;121" "5;76" "5;226")
            list(GET case 0 animation)
            list(GET case 1 frames)
            foreach(side right left)
                set(extra "")
                if(view STREQUAL "rig")
                    list(APPEND extra --rig)
                endif()
                if(side STREQUAL "left")
                    list(APPEND extra --left)
                endif()
                set(name viewer_framing_${view}_${animation}_${frames}_${side})
                add_test(NAME ${name}
                         COMMAND "${XVFB_RUN}" -a -s "-screen 0 1280x720x24"
                                 $<TARGET_FILE:shoulder_viewer> --headless --frames ${frames}
                                 --animation ${animation} ${extra}
                                 --screenshot "${CMAKE_CURRENT_BINARY_DIR}/${name}.png")
                set_tests_properties(${name} PROPERTIES FIXTURES_SETUP ${name})
                add_test(NAME ${name}_inside
                         COMMAND png_check "${CMAKE_CURRENT_BINARY_DIR}/${name}.png" --panels 2 --top 150)
                set_tests_properties(${name}_inside PROPERTIES FIXTURES_REQUIRED ${name})
            endforeach()
        endforeach()
    endforeach()
    # Every animation, both interpolations and both sides render.
    foreach(animation 1 3 4 5)
        add_test(NAME viewer_animation_${animation}
                 COMMAND "${XVFB_RUN}" -a $<TARGET_FILE:shoulder_viewer> --headless --frames 30
                         --animation ${animation} --slerp --left --orbit)
    endforeach()
endif()
# Without a display it says so and how to run headless.
add_test(NAME viewer_without_display
         COMMAND "${CMAKE_COMMAND}" -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY
                 $<TARGET_FILE:shoulder_viewer> --headless)
set_tests_properties(viewer_without_display PROPERTIES PASS_REGULAR_EXPRESSION "no display.*xvfb-run")
