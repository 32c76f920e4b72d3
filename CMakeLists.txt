cmake_minimum_required(VERSION 3.18)
project(rtpreview VERSION 1.0.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(RT_SANITIZE "" CACHE STRING "Sanitizers to build with: empty, 'address,undefined' or 'thread'")
# On by default: the shadow-ray packets are SIMD loops that need AVX2 to pay off, and the build
# always runs on the machine that renders. AVX-512 stays off so valgrind can run the binaries
# (on this machine kind's Zen cores it has the throughput of AVX2 anyway).
option(RT_NATIVE "Optimise for this machine's CPU (-march=native, without AVX-512)" ON)
option(RT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RT_BUILD_GUI "Build rt-shot and rt-preview" ON)

add_compile_options(-Wall -Wextra)
# No FMA contraction: a packet kernel and its scalar twin must round identically. No errno from
# sqrt and no floating-point traps (we never unmask them; results are unchanged), so the packet
# loops need no branch around a sqrt or a division and vectorise.
add_compile_options(-ffp-contract=off -fno-math-errno -fno-trapping-math)
if(RT_NATIVE)
  add_compile_options(-march=native -mno-avx512f)
else()
  # Without AVX, GCC and Clang note that the 32-byte vectors of core/geometry/lanes.h pass
  # differently than in AVX builds: irrelevant, the whole project is built with one set of flags.
  add_compile_options(-Wno-psabi)
endif()
if(RT_SANITIZE)
  add_compile_options(-fsanitize=${RT_SANITIZE} -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${RT_SANITIZE})
  if(RT_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
endif()

# libFuzzer targets (tests/fuzz); clang only. Everything is instrumented for coverage, only the
# fuzz executables link the fuzzer's main. Combine with RT_SANITIZE=address,undefined.
option(RT_FUZZ "Build the libFuzzer targets in tests/fuzz (clang)" OFF)
if(RT_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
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

# The command-line parser and main() skeleton of the four programs.
file(GLOB RT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/cli/*.cpp)
add_library(rt_cli STATIC ${RT_CLI_SOURCES})
target_include_directories(rt_cli PUBLIC ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(rt_cli PUBLIC rtcore)
target_compile_definitions(rt_cli PRIVATE RT_VERSION="${PROJECT_VERSION}")

file(GLOB RT_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/render/*.cpp)
add_executable(rt-render ${RT_RENDER_SOURCES})
target_link_libraries(rt-render PRIVATE rt_cli)

# The edit model of a scene document and the per-user state, without GL or ImGui (rt-preview,
# rt-shot and the tests share it).
file(GLOB RT_DOCUMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/document/*.cpp)
add_library(rt_document STATIC ${RT_DOCUMENT_SOURCES})
target_include_directories(rt_document PUBLIC ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(rt_document PUBLIC rtcore)

find_package(benchmark REQUIRED)
# rt-bench: the report's parts are GL-free and unit-tested (rt-tests links all but main.cpp and
# the Google Benchmark cases).
file(GLOB RT_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/bench/*.cpp)
# The Embree 3 backend (Debian's libembree-dev), only where CMake finds it: rt-bench then times
# Embree beside us; without it rt-bench says so and shows the typed-in reference.
find_package(embree 3 CONFIG QUIET)
if(NOT embree_FOUND)
  list(FILTER RT_BENCH_SOURCES EXCLUDE REGEX "/app/bench/embree_backend\\.cpp$")
endif()
set(RT_BENCH_LIB_SOURCES ${RT_BENCH_SOURCES})
list(FILTER RT_BENCH_LIB_SOURCES EXCLUDE REGEX "/app/bench/(main|micro)\\.cpp$")
add_executable(rt-bench ${RT_BENCH_SOURCES})
target_link_libraries(rt-bench PRIVATE rtcore benchmark::benchmark)
target_compile_definitions(rt-bench PRIVATE RT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
if(embree_FOUND)
  message(STATUS "rt-bench: Embree ${embree_VERSION} found, its backend is built")
  target_link_libraries(rt-bench PRIVATE embree)
  target_compile_definitions(rt-bench PRIVATE RT_HAVE_EMBREE=1)
else()
  message(STATUS "rt-bench: Embree 3 not found, rt-bench is built without its Embree backend")
endif()

# The presenter and the Controls panel, built once as an OBJECT library (STACK.md §1): it calls
# GL through plain prototypes and links no GL library; each executable brings the one that
# resolves them (libOSMesa for rt-shot). Its objects come before -limgui on the link line, so
# the prebuilt (dlopen) OpenGL3 backend in libimgui.a is never picked up.
if(RT_BUILD_GUI)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  find_file(IMGUI_IMPL_OPENGL3_CPP imgui_impl_opengl3.cpp
    PATHS /usr/share/doc/libimgui-dev/examples/backends NO_DEFAULT_PATH REQUIRED)
  file(GLOB RT_PRESENT_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_SOURCE_DIR}/app/present/*.cpp ${CMAKE_SOURCE_DIR}/app/ui/*.cpp)
  add_library(rt_present OBJECT ${RT_PRESENT_SOURCES})
  target_include_directories(rt_present PUBLIC ${CMAKE_SOURCE_DIR}/app /usr/include/imgui/backends)
  target_compile_definitions(rt_present
    PUBLIC IMGUI_IMPL_OPENGL_LOADER_CUSTOM GL_GLEXT_PROTOTYPES
    PRIVATE IMGUI_IMPL_OPENGL3_CPP="${IMGUI_IMPL_OPENGL3_CPP}" SHADER_DIR="${CMAKE_SOURCE_DIR}/shaders")
  target_link_libraries(rt_present PUBLIC rt_document PkgConfig::IMGUI)

  file(GLOB RT_SHOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/shot/*.cpp)
  add_executable(rt-shot ${RT_SHOT_SOURCES})
  target_link_libraries(rt-shot PRIVATE rt_present rt_cli PkgConfig::OSMESA)
  # The shaders are loaded at run time; a copy next to the binary is found first.
  add_custom_command(TARGET rt-shot POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_SOURCE_DIR}/shaders $<TARGET_FILE_DIR:rt-shot>/shaders)

  # The window: GLFW (which dlopens libGL itself) and glvnd's libOpenGL resolve the presenter's
  # gl* calls. Never libOSMesa in this executable (STACK.md §2).
  find_package(glfw3 3.3 REQUIRED)
  find_package(OpenGL REQUIRED)
  file(GLOB RT_PREVIEW_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/preview/*.cpp)
  add_executable(rt-preview ${RT_PREVIEW_SOURCES})
  target_link_libraries(rt-preview PRIVATE rt_present rt_cli glfw OpenGL::GL)
  target_compile_definitions(rt-preview PRIVATE RT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_custom_command(TARGET rt-preview POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_SOURCE_DIR}/shaders $<TARGET_FILE_DIR:rt-preview>/shaders)
endif()

if(RT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB RT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp ${CMAKE_SOURCE_DIR}/tests/hard/*.cpp)
  # The GL-free parts of app/ (letterbox maths, --set names) are unit-tested directly.
  add_executable(rt-tests ${RT_TEST_SOURCES}
    ${CMAKE_SOURCE_DIR}/app/present/letterbox.cpp ${CMAKE_SOURCE_DIR}/app/preview/navigation.cpp
    ${RT_BENCH_LIB_SOURCES})
  target_include_directories(rt-tests PRIVATE ${CMAKE_SOURCE_DIR}/app)
  target_link_libraries(rt-tests PRIVATE rt_document PkgConfig::STB GTest::gtest GTest::gtest_main)
  if(embree_FOUND)
    target_link_libraries(rt-tests PRIVATE embree)
    target_compile_definitions(rt-tests PRIVATE RT_HAVE_EMBREE=1)
  endif()
  target_compile_definitions(rt-tests PRIVATE
    RT_SOURCE_DIR="${CMAKE_SOURCE_DIR}" RT_RENDER_EXE="$<TARGET_FILE:rt-render>")
  add_dependencies(rt-tests rt-render)
  if(RT_BUILD_GUI)
    target_compile_definitions(rt-tests PRIVATE RT_SHOT_EXE="$<TARGET_FILE:rt-shot>"
      RT_PREVIEW_EXE="$<TARGET_FILE:rt-preview>")
    add_dependencies(rt-tests rt-shot rt-preview)
  endif()
  include(GoogleTest)
  gtest_discover_tests(rt-tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/tests/seed-scenes
    DISCOVERY_TIMEOUT 60)
endif()

if(RT_FUZZ)
  foreach(target fuzz_parser fuzz_height_map)
    add_executable(${target} tests/fuzz/${target}.cpp)
    target_link_libraries(${target} PRIVATE rtcore)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
