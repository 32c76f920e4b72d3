cmake_minimum_required(VERSION 3.18)
project(rtpreview VERSION 1.0.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
# BUILD_TESTING (default ON) decides whether rt-tests is built; include(CTest) also enables ctest.
include(CTest)

set(RT_SANITIZE "" CACHE STRING "Sanitizers to build with: empty, 'address,undefined' or 'thread'")
# Off by default: the binaries (and the Debian package) then run on every x86-64 CPU and use AVX2
# where it has it, through runtime dispatch (RT_ISA_COPIES below). On, everything is built for this
# machine; AVX-512 stays off so valgrind can run the binaries, FMA as in the AVX2 copy below.
option(RT_NATIVE "Optimise for this machine's CPU (-march=native, without AVX-512 and FMA)" OFF)
option(RT_BUILD_GUI "Build rt-shot and rt-preview" ON)
# Debug builds check their structures' invariants (core/base/invariants.h); this turns the checks on
# in optimised builds too (the sanitizer presets do).
option(RT_CHECK_INVARIANTS "Check invariants (BVHs, undo steps) in optimised builds" OFF)
if(RT_CHECK_INVARIANTS)
  add_compile_definitions(RT_CHECK_INVARIANTS)
endif()

# Warnings for our own targets only (a project that adds this one with add_subdirectory keeps its own).
function(rt_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
endfunction()

# The flags below are the code's own contract, so they apply to every target of this directory.
# No FMA contraction: a packet kernel and its scalar twin must round identically. No errno from
# sqrt and no floating-point traps (we never unmask them; results are unchanged), so the packet
# loops need no branch around a sqrt or a division and vectorise.
add_compile_options(-ffp-contract=off -fno-math-errno -fno-trapping-math)
if(RT_NATIVE)
  add_compile_options(-march=native -mno-avx512f -mno-fma)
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
file(GLOB RT_CORE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/*/*.cpp)
add_library(rtcore STATIC ${RT_CORE_SOURCES})
target_include_directories(rtcore PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(rtcore PUBLIC glm::glm Threads::Threads PRIVATE PkgConfig::STB)
rt_warnings(rtcore)

# Runtime dispatch (docs/dispatch.md): the portable build compiles the code that runs per ray once
# more for each x86-64 level of RT_ISA_COPIES (an AVX-512 copy did not pay), and
# base/isa_level.cpp picks the highest this CPU runs. A copy is linked into one object whose
# symbols are all made local but its tables of entry points (the tile kernels and the BVH builder), so that none of its functions,
# nor its copies of inline and template functions, can stand in for the base ones. RT_NATIVE
# builds everything for this machine and needs no copy; Clang 14 lacks
# __builtin_cpu_supports("x86-64-v3"), so its builds (the fuzz targets) have none either.
set(RT_HOT_SOURCES render/render.cpp render/tile_shading.cpp render/tile_pools.cpp render/camera.cpp
  render/kernel_table.cpp lighting/lighting.cpp lighting/adaptive_shadow.cpp lighting/occluders.cpp
  lighting/shadow_ray_packet.cpp lighting/shadow_query.cpp lighting/shadow_calc.cpp lighting/shadow_ray.cpp
  lighting/shadow_error_estimate.cpp
  accel/traversal.cpp accel/culling.cpp accel/bvh.cpp accel/builder_table.cpp geometry/intersect.cpp texture/bump.cpp texture/checker.cpp texture/height_map.cpp)
list(TRANSFORM RT_HOT_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/core/)
# -mno-fma: GCC 12's vectoriser fuses a multiply and an add into vfmaddsub despite
# -ffp-contract=off (make_ray_cone_to_ball did), which would round differently from the base build.
set(RT_ISA_FLAGS_avx2 -march=x86-64-v3 -mno-fma)
if(NOT RT_NATIVE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
   AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_OBJCOPY AND CMAKE_OBJDUMP)
  set(RT_ISA_COPIES avx2)
endif()
# A copy must have no start-up code (core/render/check_kernel_copy.cmake); the sanitizers add their own.
if(NOT RT_SANITIZE)
  set(RT_CHECK_KERNEL_COPY COMMAND ${CMAKE_COMMAND} -DOBJDUMP=${CMAKE_OBJDUMP} -DOBJECT=<object>
    -P ${PROJECT_SOURCE_DIR}/core/render/check_kernel_copy.cmake)
endif()
foreach(level IN LISTS RT_ISA_COPIES)
  set(objects rt_kernels_${level})
  add_library(${objects} OBJECT ${RT_HOT_SOURCES})
  target_compile_options(${objects} PRIVATE ${RT_ISA_FLAGS_${level}} -fno-gnu-unique)
  target_compile_definitions(${objects} PRIVATE RT_ISA_LEVEL=${level})
  target_include_directories(${objects} PRIVATE ${PROJECT_SOURCE_DIR}/core)
  target_link_libraries(${objects} PRIVATE glm::glm PkgConfig::STB)
  rt_warnings(${objects})
  # --force-group-allocation dissolves the COMDAT groups, which the final link would otherwise
  # merge with the base build's by name.
  set(merged ${PROJECT_BINARY_DIR}/rt_kernels_${level}.o)
  string(REPLACE <object> ${merged} check "${RT_CHECK_KERNEL_COPY}")
  add_custom_command(OUTPUT ${merged}
    COMMAND ${CMAKE_CXX_COMPILER} -r -nostdlib -Wl,--force-group-allocation -o ${merged}.all
      "$<TARGET_OBJECTS:${objects}>"
    COMMAND ${CMAKE_OBJCOPY} --keep-global-symbol=rt_tile_kernels_${level}
      --keep-global-symbol=rt_bvh_builder_${level} ${merged}.all ${merged}
    ${check}
    DEPENDS ${objects} "$<TARGET_OBJECTS:${objects}>" ${PROJECT_SOURCE_DIR}/core/render/check_kernel_copy.cmake
    COMMENT "Linking the ${level} copy of the hot kernels" COMMAND_EXPAND_LISTS VERBATIM)
  target_sources(rtcore PRIVATE ${merged})
  string(TOUPPER ${level} LEVEL)
  set_property(SOURCE ${PROJECT_SOURCE_DIR}/core/render/kernel_dispatch.cpp
    ${PROJECT_SOURCE_DIR}/core/base/isa_level.cpp ${PROJECT_SOURCE_DIR}/core/accel/bvh_dispatch.cpp APPEND PROPERTY
    COMPILE_DEFINITIONS RT_KERNELS_${LEVEL})
endforeach()

# The command-line parser and main() skeleton of the four programs.
file(GLOB RT_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/app/cli/*.cpp)
add_library(rt_cli STATIC ${RT_CLI_SOURCES})
target_include_directories(rt_cli PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(rt_cli PUBLIC rtcore)
# Installed programs find their data relative to their own folder (app/cli/data_dir.h).
set(RT_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/rtpreview)
file(RELATIVE_PATH RT_BIN_TO_DATA ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
  ${CMAKE_INSTALL_PREFIX}/${RT_INSTALL_DATADIR})
target_compile_definitions(rt_cli PRIVATE RT_VERSION="${PROJECT_VERSION}" RT_BIN_TO_DATA="${RT_BIN_TO_DATA}")
rt_warnings(rt_cli)

file(GLOB RT_RENDER_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/app/render/*.cpp)
add_executable(rt-render ${RT_RENDER_SOURCES})
target_link_libraries(rt-render PRIVATE rt_cli)
rt_warnings(rt-render)

# The edit model of a scene document and the per-user state, without GL or ImGui (rt-preview,
# rt-shot and the tests share it).
file(GLOB RT_DOCUMENT_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/app/document/*.cpp)
add_library(rt_document STATIC ${RT_DOCUMENT_SOURCES})
target_include_directories(rt_document PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(rt_document PUBLIC rtcore)
rt_warnings(rt_document)

# rt-bench: the report's parts are GL-free and unit-tested (rt-tests links all but main.cpp and
# the Google Benchmark cases). Without Google Benchmark, rt-bench is built without --micro.
find_package(benchmark QUIET)
file(GLOB RT_BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/app/bench/*.cpp)
# The Embree 3 backend (Debian's libembree-dev), only where CMake finds it: rt-bench then times
# Embree beside us; without it rt-bench says so and shows the typed-in reference.
find_package(embree 3 CONFIG QUIET)
if(NOT embree_FOUND)
  list(FILTER RT_BENCH_SOURCES EXCLUDE REGEX "/app/bench/embree_(backend|float|trials)\\.cpp$")
endif()
# The float renderer stands for a program of its own built with -O3 -march=native: its hot
# functions have copies per x86-64 level (target_clones), and its arithmetic may fuse.
set_source_files_properties(${PROJECT_SOURCE_DIR}/app/bench/embree_float.cpp PROPERTIES COMPILE_OPTIONS
                            "-O3;-ffp-contract=fast")
set(RT_BENCH_LIB_SOURCES ${RT_BENCH_SOURCES})
list(FILTER RT_BENCH_LIB_SOURCES EXCLUDE REGEX "/app/bench/(main|micro)\\.cpp$")
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: rt-bench is built without --micro")
  list(FILTER RT_BENCH_SOURCES EXCLUDE REGEX "/app/bench/micro\\.cpp$")
endif()
add_executable(rt-bench ${RT_BENCH_SOURCES})
target_link_libraries(rt-bench PRIVATE rt_cli)
if(benchmark_FOUND)
  target_link_libraries(rt-bench PRIVATE benchmark::benchmark)
  target_compile_definitions(rt-bench PRIVATE RT_HAVE_BENCHMARK)
endif()
target_compile_definitions(rt-bench PRIVATE RT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(embree_FOUND)
  message(STATUS "rt-bench: Embree ${embree_VERSION} found, its backend is built")
  target_link_libraries(rt-bench PRIVATE embree)
  target_compile_definitions(rt-bench PRIVATE RT_HAVE_EMBREE=1)
else()
  message(STATUS "rt-bench: Embree 3 not found, rt-bench is built without its Embree backend")
endif()
rt_warnings(rt-bench)

# The presenter, our ImGui renderer and the panels, built once as an OBJECT library. They call
# GL through a table of function pointers (app/present/gl_api.h) filled from the context's own
# loader, so no GL library is linked for them (docs/gl-stack.md). Build-time needs: the GL and
# EGL headers (libgl-dev, libegl-dev), ImGui; no OSMesa package and nothing under /usr/share/doc.
if(RT_BUILD_GUI)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  find_path(RT_GL_INCLUDE_DIR GL/glcorearb.h REQUIRED)
  find_path(RT_EGL_INCLUDE_DIR EGL/egl.h REQUIRED)
  file(GLOB RT_PRESENT_SOURCES CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/app/present/*.cpp ${PROJECT_SOURCE_DIR}/app/ui/*.cpp)
  add_library(rt_present OBJECT ${RT_PRESENT_SOURCES})
  target_include_directories(rt_present PUBLIC ${PROJECT_SOURCE_DIR}/app ${RT_GL_INCLUDE_DIR})
  target_compile_definitions(rt_present PRIVATE SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
  target_link_libraries(rt_present PUBLIC rt_document rt_cli PkgConfig::IMGUI)
  rt_warnings(rt_present)

  # rt-shot loads libOSMesa.so.8 or libEGL.so.1 at run time (dlopen) and links neither: a binary
  # that needs libOSMesa does not start where Mesa 25.1 or later removed it.
  file(GLOB RT_SHOT_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/app/shot/*.cpp)
  add_executable(rt-shot ${RT_SHOT_SOURCES})
  target_include_directories(rt-shot PRIVATE ${RT_EGL_INCLUDE_DIR})
  target_link_libraries(rt-shot PRIVATE rt_present rt_cli ${CMAKE_DL_LIBS})
  rt_warnings(rt-shot)
  # The shaders are loaded at run time; a copy next to the binary is found first.
  add_custom_command(TARGET rt-shot POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/shaders $<TARGET_FILE_DIR:rt-shot>/shaders)

  # The window: GLFW dlopens libGL itself, and glfwGetProcAddress fills the GL table.
  find_package(glfw3 3.3 REQUIRED)
  file(GLOB RT_PREVIEW_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/app/preview/*.cpp)
  add_executable(rt-preview ${RT_PREVIEW_SOURCES})
  target_link_libraries(rt-preview PRIVATE rt_present rt_cli glfw)
  rt_warnings(rt-preview)
  target_compile_definitions(rt-preview PRIVATE RT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_custom_command(TARGET rt-preview POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/shaders $<TARGET_FILE_DIR:rt-preview>/shaders)
endif()

if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  file(GLOB RT_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/hard/*.cpp)
  # The GL-free parts of app/ (letterbox maths, the selection overlay, navigation and framing,
  # dragging, keys, layout, the Render section's status words, the Scene list's filter, where
  # screenshots go) are unit-tested directly.
  add_executable(rt-tests ${RT_TEST_SOURCES}
    ${PROJECT_SOURCE_DIR}/app/present/letterbox.cpp ${PROJECT_SOURCE_DIR}/app/present/selection_overlay.cpp
    ${PROJECT_SOURCE_DIR}/app/preview/navigation.cpp ${PROJECT_SOURCE_DIR}/app/preview/framing.cpp
    ${PROJECT_SOURCE_DIR}/app/preview/keys.cpp ${PROJECT_SOURCE_DIR}/app/preview/object_drag.cpp
    ${PROJECT_SOURCE_DIR}/app/preview/screenshot.cpp
    ${PROJECT_SOURCE_DIR}/app/ui/layout.cpp ${PROJECT_SOURCE_DIR}/app/ui/render_status.cpp
    ${PROJECT_SOURCE_DIR}/app/ui/scene_list.cpp ${RT_BENCH_LIB_SOURCES})
  target_include_directories(rt-tests PRIVATE ${PROJECT_SOURCE_DIR}/app)
  target_link_libraries(rt-tests PRIVATE rt_document rt_cli PkgConfig::STB GTest::gtest GTest::gtest_main)
  if(embree_FOUND)
    target_link_libraries(rt-tests PRIVATE embree)
    target_compile_definitions(rt-tests PRIVATE RT_HAVE_EMBREE=1)
  endif()
  rt_warnings(rt-tests)
  target_compile_definitions(rt-tests PRIVATE
    RT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" RT_RENDER_EXE="$<TARGET_FILE:rt-render>"
    RT_BENCH_EXE="$<TARGET_FILE:rt-bench>")
  add_dependencies(rt-tests rt-render rt-bench)
  if(RT_BUILD_GUI)
    target_compile_definitions(rt-tests PRIVATE RT_SHOT_EXE="$<TARGET_FILE:rt-shot>"
      RT_PREVIEW_EXE="$<TARGET_FILE:rt-preview>")
    add_dependencies(rt-tests rt-shot rt-preview)
    # The presenter in a headless context of the test process itself (tests/test_presenter_gl.cpp).
    target_sources(rt-tests PRIVATE
      ${PROJECT_SOURCE_DIR}/app/present/gl_api.cpp ${PROJECT_SOURCE_DIR}/app/present/gl_program.cpp
      ${PROJECT_SOURCE_DIR}/app/present/presenter.cpp ${PROJECT_SOURCE_DIR}/app/present/shader_dir.cpp
      ${PROJECT_SOURCE_DIR}/app/shot/headless_context.cpp ${PROJECT_SOURCE_DIR}/app/shot/osmesa_context.cpp
      ${PROJECT_SOURCE_DIR}/app/shot/egl_context.cpp ${PROJECT_SOURCE_DIR}/app/shot/shared_library.cpp)
    target_include_directories(rt-tests PRIVATE ${RT_GL_INCLUDE_DIR} ${RT_EGL_INCLUDE_DIR})
    # The UI goldens are chosen by the ImGui version (tests/window_golden.h).
    target_compile_definitions(rt-tests PRIVATE RT_GL_TESTS SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders"
      RT_IMGUI_VERSION="${IMGUI_VERSION}")
    target_link_libraries(rt-tests PRIVATE ${CMAKE_DL_LIBS})
    # The window tests drop files and close the window with our own small X client (xdotool
    # cannot drag files, and its windowclose destroys the window instead of asking it to close).
    find_package(X11)
    if(X11_FOUND)
      add_executable(x11_client tests/gui/x11_client.cpp)
      target_link_libraries(x11_client PRIVATE X11::X11)
      rt_warnings(x11_client)
      target_compile_definitions(rt-tests PRIVATE RT_X11_CLIENT_EXE="$<TARGET_FILE:x11_client>")
      add_dependencies(rt-tests x11_client)
    endif()
  endif()
  # NO_PRETTY_VALUES: a value-parameterised test is named by its name generator alone, never by
  # the bytes of its parameter. tests/labels.cmake then gives each test its ctest labels.
  include(GoogleTest)
  gtest_discover_tests(rt-tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/tests/seed-scenes
    DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES TEST_LIST rt_tests)
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${PROJECT_SOURCE_DIR}/tests/labels.cmake)
endif()

if(RT_FUZZ)
  foreach(target fuzz_parser fuzz_height_map)
    add_executable(${target} tests/fuzz/${target}.cpp)
    target_link_libraries(${target} PRIVATE rtcore)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    rt_warnings(${target})
  endforeach()
endif()

# Install and package (README "Install"): the programs, the data they find relative to their own
# folder (app/cli/data_dir.h), man pages made by help2man from --help and --version, the desktop
# entry, an icon rendered by rt-render, the .rt MIME type, and a Debian package through CPack.
set(RT_PROGRAMS rt-render rt-bench)
if(RT_BUILD_GUI)
  list(APPEND RT_PROGRAMS rt-shot rt-preview)
endif()
install(TARGETS ${RT_PROGRAMS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES scenes/default.rt DESTINATION ${RT_INSTALL_DATADIR}/scenes)
install(DIRECTORY scenes/textures DESTINATION ${RT_INSTALL_DATADIR}/scenes)
# rt-bench's scenes in the layout of tests/seed-scenes (app/bench/scenes.h).
install(DIRECTORY tests/seed-scenes/perf tests/seed-scenes/textures DESTINATION ${RT_INSTALL_DATADIR}/bench)
install(FILES tests/seed-scenes/valid/stress_200_objects.rt DESTINATION ${RT_INSTALL_DATADIR}/bench/valid)
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})

find_program(RT_HELP2MAN help2man)
find_program(RT_GZIP gzip)
if(RT_HELP2MAN AND RT_GZIP)
  set(rt_man_rt-render "render a .rt scene to an image")
  set(rt_man_rt-bench "measure the ray tracer's speed against its error")
  set(rt_man_rt-shot "render rt-preview's window, panels included, without a display")
  set(rt_man_rt-preview "view and edit a .rt ray tracing scene in a window")
  set(RT_MAN_PAGES "")
  foreach(program IN LISTS RT_PROGRAMS)
    set(page ${PROJECT_BINARY_DIR}/man/${program}.1)
    add_custom_command(OUTPUT ${page}.gz
      COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/man
      COMMAND ${RT_HELP2MAN} --no-info --section=1 "--name=${rt_man_${program}}" --output=${page}
        $<TARGET_FILE:${program}>
      COMMAND ${RT_GZIP} -9nf ${page}
      DEPENDS ${program} VERBATIM)
    list(APPEND RT_MAN_PAGES ${page}.gz)
  endforeach()
  add_custom_target(man ALL DEPENDS ${RT_MAN_PAGES})
  install(FILES ${RT_MAN_PAGES} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "help2man or gzip not found: no man pages")
endif()

if(RT_BUILD_GUI)
  install(DIRECTORY shaders/ DESTINATION ${RT_INSTALL_DATADIR}/shaders)
  install(FILES app/desktop/rtpreview.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES app/desktop/rtpreview-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
    RENAME rtpreview.xml)
  set(RT_ICON ${PROJECT_BINARY_DIR}/icon/rtpreview.png)
  add_custom_command(OUTPUT ${RT_ICON}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/icon
    COMMAND rt-render ${PROJECT_SOURCE_DIR}/app/desktop/icon.rt -o ${RT_ICON} --width 256 --height 256
      --samples 64 --quiet --no-warnings
    DEPENDS rt-render ${PROJECT_SOURCE_DIR}/app/desktop/icon.rt VERBATIM)
  add_custom_target(icon ALL DEPENDS ${RT_ICON})
  install(FILES ${RT_ICON} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/256x256/apps)
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME rtpreview)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "interactive CPU ray tracer for .rt scenes with soft shadows")
set(CPACK_PACKAGE_DESCRIPTION "rt-preview shows a .rt scene in a window that refines pass by pass and edits it;
rt-render writes images without GL, rt-shot renders the window headless (OSMesa or EGL) and
rt-bench measures speed against error.")
set(CPACK_PACKAGE_CONTACT "rtpreview developers <rtpreview@example.org>")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
# The libraries the binaries link (dpkg-shlibdeps), and those rt-shot and GLFW load at run time:
# EGL with Mesa's software driver, libGL for the window; OSMesa only where Mesa still has it.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libegl1, libegl-mesa0, libgl1, libgl1-mesa-dri, fonts-dejavu-core")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libosmesa6")
include(CPack)
