cmake_minimum_required(VERSION 3.22)
project(occam VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Position-independent code throughout: the Python module (core/python) links the static
# libraries into a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(OCCAM_WERROR "Treat compiler warnings as errors" OFF)
option(OCCAM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OCCAM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(OCCAM_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(OCCAM_BUILD_PYTHON "Build the Python module occam (core/python)" ON)
option(OCCAM_FUZZ "Build the libFuzzer targets (clang), everything with ASan and UBSan" OFF)

# Threads must be found before glslang: its exported targets name Threads::Threads.
find_package(Threads REQUIRED)
find_package(Vulkan 1.3 REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(Eigen3 3.4 CONFIG REQUIRED)
find_package(OpenEXR 3 CONFIG REQUIRED)
find_package(PNG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(embree 3 CONFIG REQUIRED)
find_package(TBB CONFIG REQUIRED)
find_package(assimp CONFIG REQUIRED)
find_package(tomlplusplus CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(md4c CONFIG REQUIRED)  # the reports' Markdown as HTML (core/io/markdown_html.h)

find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
find_program(SPIRV_VAL spirv-val REQUIRED)

# -Wno-missing-field-initializers: the `VkFoo x{VK_STRUCTURE_TYPE_...}` idiom. -Wno-restrict: g++ 12
# reports false positives inside std::string at -O3 (GCC bug 105329).
add_compile_options(-Wall -Wextra -Wshadow -Wno-missing-field-initializers)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(OCCAM_WERROR)
  add_compile_options(-Werror)
endif()
if(OCCAM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(OCCAM_SANITIZE)
endif()

if(OCCAM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "OCCAM_FUZZ needs clang (the fuzz preset names clang++-15)")
  endif()
  # Every library of occam is instrumented for coverage and checked; only the fuzz targets link
  # libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(core/util/runtime_files.cmake)
include(shaders/compile_shaders.cmake)

add_subdirectory(shaders)
add_subdirectory(core)
add_subdirectory(cameras)

add_executable(occam core/cli/main.cpp core/cli/render_command.cpp core/cli/cameras_command.cpp
                     core/cli/methods_command.cpp
                     core/cli/run_command.cpp core/cli/compare_command.cpp
                     core/cli/cluster_commands.cpp core/cli/score_command.cpp
                     core/cli/usage.cpp core/cli/folder_flag.cpp)
target_link_libraries(occam PRIVATE occam_engine CLI11::CLI11 nlohmann_json::nlohmann_json)
add_dependencies(occam occam_shaders)
install(TARGETS occam RUNTIME DESTINATION bin)
add_subdirectory(experiments)
# Not with the sanitizers: a Python process would need their runtimes preloaded.
if(OCCAM_BUILD_PYTHON AND NOT OCCAM_SANITIZE AND NOT OCCAM_FUZZ)
  add_subdirectory(core/python)
endif()

if(OCCAM_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
if(OCCAM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OCCAM_BUILD_BENCH)
  find_package(benchmark CONFIG REQUIRED)
  add_subdirectory(bench)
endif()
