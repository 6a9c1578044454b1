# The libFuzzer target over loading, validation and normal generation, as its own project so the main
# g++ build is unaffected. Configure with clang:
#   cmake -S tests/fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang
# tests/fuzz/run_fuzz.sh builds it and runs it for a bounded time.
cmake_minimum_required(VERSION 3.18)
project(LightLabFuzz LANGUAGES C CXX)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "libFuzzer needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# LightLab itself, instrumented throughout; EXCLUDE_FROM_ALL builds only what the target links.
set(LIGHTLAB_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(LIGHTLAB_BUILD_EDITOR OFF CACHE BOOL "" FORCE)
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer)
add_link_options(-fsanitize=address,undefined)
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../.. lightlab EXCLUDE_FROM_ALL)

add_executable(gltf_fuzz gltf_fuzz.cpp)
target_link_libraries(gltf_fuzz PRIVATE lightlab_render)
target_link_options(gltf_fuzz PRIVATE -fsanitize=fuzzer)
