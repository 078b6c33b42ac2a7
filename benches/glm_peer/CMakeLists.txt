# The GLM peer benchmark: a straightforward GLM implementation of paper mode
# next to the library's single and batch calls, same inputs, same run.
#   cmake -S benches/glm_peer -B build/peer -DCMAKE_PREFIX_PATH=build/prefix -DCMAKE_BUILD_TYPE=Release
#   cmake --build build/peer && build/peer/glm_peer data/ludewig2009.csv
# ctest runs a short, untimed agreement check (the peer and the library agree).
cmake_minimum_required(VERSION 3.16)
project(shoulder_ik_glm_peer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()
find_package(shoulder_ik 0.2 CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
add_executable(glm_peer glm_peer.cpp)
target_compile_options(glm_peer PRIVATE -Wall -Wextra -Werror)
target_link_libraries(glm_peer PRIVATE shoulder_ik::shoulder_ik glm::glm)
enable_testing()
add_test(NAME glm_peer_agreement
         COMMAND glm_peer "${CMAKE_CURRENT_SOURCE_DIR}/../../data/ludewig2009.csv" --count 20000 --repeats 1)
set_tests_properties(glm_peer_agreement PROPERTIES PASS_REGULAR_EXPRESSION "agreement holds")
