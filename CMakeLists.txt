cmake_minimum_required(VERSION 3.22)
project(tac2motion VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The libraries are linked into the Python module (python/) as well.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # Paths relative to the source tree: a second clone hits the same cache.
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env
      CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} ${CCACHE_PROGRAM})
endif()

option(T2M_WERROR "Treat warnings as errors" ON)
add_compile_options(-Wall -Wextra)
if(T2M_WERROR)
  add_compile_options(-Werror)
endif()

find_package(Threads REQUIRED)
find_package(mujoco REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Torch REQUIRED)

# Each source folder is one library; apps/ links them into `tac2motion`.
add_subdirectory(common)
add_subdirectory(model)
add_subdirectory(sim)
add_subdirectory(optimization)
add_subdirectory(hw)
add_subdirectory(rl)
add_subdirectory(apps)
add_subdirectory(python)  # `import tac2motion` when pybind11 is found

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_subdirectory(benchmarks)
endif()
