cmake_minimum_required(VERSION 3.25)
project(hudsim VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(HUDSIM_PEERS "Build the side-by-side peer benchmark (MuJoCo, ODE dynamics, Simbody)" OFF)
option(HUDSIM_FUZZ "Build the libFuzzer targets (needs clang-14 and libclang-rt-14-dev)" OFF)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# Every dependency is a Debian package found by CMake; nothing is downloaded.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs highgui freetype)
find_package(assimp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

set(HUDSIM_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(HUDSIM_FONT "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf" CACHE FILEPATH "TrueType font of the HUD")

enable_testing()
add_subdirectory(dsl)
add_subdirectory(engine)
add_subdirectory(physics)
add_subdirectory(hud)
add_subdirectory(tools)
add_subdirectory(tests)
