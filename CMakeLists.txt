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

# The presenter, our ImGui renderer and the panels, built once as an OBJECT library. They call
# GL through a table of function pointers (app/present/gl_api.h) filled from the context's own
# loader, so no GL library is linked for them (docs/gl-stack.md). Build-time needs: the GL and
# EGL headers (libgl-dev, libegl-dev), ImGui; no OSMesa package and nothing under /usr/share/doc.
if(RT_BUILD_GUI)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  find_path(RT_GL_INCLUDE_DIR GL/glcorearb.h REQUIRED)
  find_path(RT_EGL_INCLUDE_DIR EGL/egl.h REQUIRED)
  file(GLOB RT_PRESENT_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_SOURCE_DIR}/app/present/*.cpp ${CMAKE_SOURCE_DIR}/app/ui/*.cpp)
  add_library(rt_present OBJECT ${RT_PRESENT_SOURCES})
  target_include_directories(rt_present PUBLIC ${CMAKE_SOURCE_DIR}/app ${RT_GL_INCLUDE_DIR})
  target_compile_definitions(rt_present PRIVATE SHADER_DIR="${CMAKE_SOURCE_DIR}/shaders")
  target_link_libraries(rt_present PUBLIC rt_document PkgConfig::IMGUI)

  # rt-shot loads libOSMesa.so.8 or libEGL.so.1 at run time (dlopen) and links neither: a binary
  # that needs libOSMesa does not start where Mesa 25.1 or later removed it.
  file(GLOB RT_SHOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/shot/*.cpp)
  add_executable(rt-shot ${RT_SHOT_SOURCES})
  target_include_directories(rt-shot PRIVATE ${RT_EGL_INCLUDE_DIR})
  target_link_libraries(rt-shot PRIVATE rt_present rt_cli ${CMAKE_DL_LIBS})
  # The shaders are loaded at run time; a copy next to the binary is found first.
  add_custom_command(TARGET rt-shot POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_SOURCE_DIR}/shaders $<TARGET_FILE_DIR:rt-shot>/shaders)

  # The window: GLFW dlopens libGL itself, and glfwGetProcAddress fills the GL table.
  find_package(glfw3 3.3 REQUIRED)
  file(GLOB RT_PREVIEW_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/preview/*.cpp)
  add_executable(rt-preview ${RT_PREVIEW_SOURCES})
  target_link_libraries(rt-preview PRIVATE rt_present rt_cli glfw)
  target_compile_definitions(rt-preview PRIVATE RT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_custom_command(TARGET rt-preview POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_SOURCE_DIR}/shaders $<TARGET_FILE_DIR:rt-preview>/shaders)
endif()

if(RT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB RT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp ${CMAKE_SOURCE_DIR}/tests/hard/*.cpp)
  # The GL-free parts of app/ (letterbox maths, the selection overlay, navigation, keys, layout) are
  # unit-tested directly.
  add_executable(rt-tests ${RT_TEST_SOURCES}
    ${CMAKE_SOURCE_DIR}/app/present/letterbox.cpp ${CMAKE_SOURCE_DIR}/app/present/selection_overlay.cpp
    ${CMAKE_SOURCE_DIR}/app/preview/navigation.cpp ${CMAKE_SOURCE_DIR}/app/preview/keys.cpp
    ${CMAKE_SOURCE_DIR}/app/ui/layout.cpp ${RT_BENCH_LIB_SOURCES})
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
    # The presenter in a headless context of the test process itself (tests/test_presenter_gl.cpp).
    target_sources(rt-tests PRIVATE
      ${CMAKE_SOURCE_DIR}/app/present/gl_api.cpp ${CMAKE_SOURCE_DIR}/app/present/gl_program.cpp
      ${CMAKE_SOURCE_DIR}/app/present/presenter.cpp ${CMAKE_SOURCE_DIR}/app/present/shader_dir.cpp
      ${CMAKE_SOURCE_DIR}/app/shot/headless_context.cpp ${CMAKE_SOURCE_DIR}/app/shot/osmesa_context.cpp
      ${CMAKE_SOURCE_DIR}/app/shot/egl_context.cpp ${CMAKE_SOURCE_DIR}/app/shot/shared_library.cpp)
    target_include_directories(rt-tests PRIVATE ${RT_GL_INCLUDE_DIR} ${RT_EGL_INCLUDE_DIR})
    target_compile_definitions(rt-tests PRIVATE RT_GL_TESTS SHADER_DIR="${CMAKE_SOURCE_DIR}/shaders")
    target_link_libraries(rt-tests PRIVATE ${CMAKE_DL_LIBS})
    # The window tests drop files and close the window with our own small X client (xdotool
    # cannot drag files, and its windowclose destroys the window instead of asking it to close).
    find_package(X11)
    if(X11_FOUND)
      add_executable(x11_client tests/gui/x11_client.cpp)
      target_link_libraries(x11_client PRIVATE X11::X11)
      target_compile_definitions(rt-tests PRIVATE RT_X11_CLIENT_EXE="$<TARGET_FILE:x11_client>")
      add_dependencies(rt-tests x11_client)
    endif()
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
