cmake_minimum_required(VERSION 3.25)
project(HopSim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HOPSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HOPSIM_WERROR "Treat warnings as errors" OFF)
option(HOPSIM_BENCHMARKS "Build the Google Benchmark programs" ON)

add_compile_options(-Wall -Wextra)
if(HOPSIM_WERROR)
  add_compile_options(-Werror)
endif()
if(HOPSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Executables land at the top of the build tree: ./monopod, ./biped, ...
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_get_variable(ODE_PRECISION ode precision)
if(NOT ODE_PRECISION STREQUAL "dDOUBLE")
  message(FATAL_ERROR "HopSim needs ODE built in double precision; ode.pc says precision=${ODE_PRECISION}")
endif()
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(CLI11 CONFIG REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(src)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
