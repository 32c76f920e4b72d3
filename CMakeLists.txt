cmake_minimum_required(VERSION 3.18)
project(rtpreview LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(RT_SANITIZE "" CACHE STRING "Sanitizers to build with: empty, 'address,undefined' or 'thread'")
option(RT_NATIVE "Optimise for this machine's CPU (-march=native)" OFF)
option(RT_BUILD_TESTS "Build the GoogleTest suite" ON)

add_compile_options(-Wall -Wextra)
if(RT_NATIVE)
  add_compile_options(-march=native)
endif()
if(RT_SANITIZE)
  add_compile_options(-fsanitize=${RT_SANITIZE} -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${RT_SANITIZE})
  if(RT_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
endif()

find_package(glm REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# The core: scene, geometry, BVH, lighting, textures, renderer, images. No GL, GLFW or ImGui.
file(GLOB RT_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/core/*/*.cpp)
add_library(rtcore STATIC ${RT_CORE_SOURCES})
target_include_directories(rtcore PUBLIC ${CMAKE_SOURCE_DIR}/core)
target_link_libraries(rtcore PUBLIC glm::glm Threads::Threads PRIVATE PkgConfig::STB)

file(GLOB RT_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/render/*.cpp)
add_executable(rt-render ${RT_RENDER_SOURCES})
target_link_libraries(rt-render PRIVATE rtcore)

find_package(benchmark REQUIRED)
add_executable(rt-bench app/bench/main.cpp)
target_link_libraries(rt-bench PRIVATE rtcore benchmark::benchmark)
target_compile_definitions(rt-bench PRIVATE RT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

if(RT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB RT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp)
  add_executable(rt-tests ${RT_TEST_SOURCES})
  target_link_libraries(rt-tests PRIVATE rtcore PkgConfig::STB GTest::gtest GTest::gtest_main)
  target_compile_definitions(rt-tests PRIVATE
    RT_SOURCE_DIR="${CMAKE_SOURCE_DIR}" RT_RENDER_EXE="$<TARGET_FILE:rt-render>")
  add_dependencies(rt-tests rt-render)
  include(GoogleTest)
  gtest_discover_tests(rt-tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/tests/seed-scenes
    DISCOVERY_TIMEOUT 60)
endif()
