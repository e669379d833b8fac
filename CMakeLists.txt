# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.25)
project(lanecast VERSION 0.1.0 DESCRIPTION "A data-oriented SIMD ray caster" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LANECAST_BUILD_TESTS "Build the doctest suite" ON)
option(LANECAST_BUILD_BENCH "Build the Google Benchmark programs" ON)
# The libFuzzer harnesses (tests/fuzz/README.md). Clang only: every target of the build, the
# library and the tests included, then carries coverage, AddressSanitizer and UBSan.
option(LANECAST_FUZZ "Build the libFuzzer harnesses of tests/fuzz (Clang only)" OFF)
if(LANECAST_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LANECAST_FUZZ=ON needs Clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- dependencies: Debian 12 packages (README: set-up) ---------------------------------------
find_package(xsimd 8.1 REQUIRED CONFIG)
# Debian 12's libxsimd-dev exports INTERFACE_LINK_LIBRARIES "xtl" but does not depend on xtl-dev,
# so linking `xsimd` fails with "cannot find -lxtl". xsimd is header-only and we do not enable
# XSIMD_ENABLE_XTL_COMPLEX: drop the bogus link item.
if(TARGET xsimd AND NOT TARGET xtl)
  set_property(TARGET xsimd PROPERTY INTERFACE_LINK_LIBRARIES "")
endif()
find_package(OpenImageIO REQUIRED CONFIG)
# Debian 12's OpenImageIO config lists /usr/include/opencv4 among its include directories without
# depending on libopencv-dev; CMake refuses non-existent include paths, so keep only the real ones.
get_target_property(_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
set(_oiio_existing "")
foreach(_dir IN LISTS _oiio_includes)
  if(EXISTS "${_dir}")
    list(APPEND _oiio_existing "${_dir}")
  endif()
endforeach()
set_property(TARGET OpenImageIO::OpenImageIO PROPERTY INTERFACE_INCLUDE_DIRECTORIES "${_oiio_existing}")
find_package(jsoncpp REQUIRED CONFIG)
find_package(TBB REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(assimp REQUIRED CONFIG)  # mesh import (src/io/mesh_import.cpp)

# ---- the flags the bitwise scalar == SIMD contract depends on ---------------------------------
# LANECAST_ARCH=x86-64-v4 is the optional AVX-512 build: the same 8-lane renderer plus 16-lane
# kernels (simd::floatv16, soa/lanes.hpp) that the kernel tests and bench_shapes also run.
set(LANECAST_ARCH "x86-64-v3" CACHE STRING "target ISA level: x86-64-v3 (default, AVX2 + FMA) or x86-64-v4 (adds 16-lane kernels)")
set_property(CACHE LANECAST_ARCH PROPERTY STRINGS x86-64-v3 x86-64-v4)
if(NOT LANECAST_ARCH MATCHES "^x86-64-v[34]$")
  message(FATAL_ERROR "LANECAST_ARCH must be x86-64-v3 or x86-64-v4, not '${LANECAST_ARCH}'")
endif()
add_library(lanecast_options INTERFACE)
target_compile_options(lanecast_options INTERFACE
  -march=${LANECAST_ARCH}  # never -march=native; the default batches stay fma3<avx2> either way
  -ffp-contract=off     # no silent a*b+c fusion: scalar and SIMD lanes round identically
  -Wall -Wextra -Wpedantic -Wshadow)

# ---- soa/: the data layer, header-only ------------------------------------------------------
add_library(lanecast_soa INTERFACE)
add_library(lanecast::soa ALIAS lanecast_soa)
target_include_directories(lanecast_soa INTERFACE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(lanecast_soa INTERFACE xsimd lanecast_options)

# ---- src/: the library tools embed ----------------------------------------------------------
set(LANECAST_SOURCES
  src/accuracy/config.cpp
  src/scene/effects.cpp
  src/scene/load_scene.cpp
  src/scene/validate.cpp
  src/scene/compile.cpp
  src/scene/budget.cpp
  src/api/scene.cpp
  src/api/scene_json.cpp
  src/accel/acceleration.cpp
  src/accel/bvh_build.cpp
  src/io/mesh_import.cpp
  src/io/image_input.cpp
  src/geometry/tessellate.cpp
  src/geometry/torus_kernels.cpp
  src/render/camera.cpp
  src/render/trace.cpp
  src/render/trace_workload.cpp
  src/render/statistics.cpp
  src/io/image_output.cpp
  src/io/output_file.cpp
  src/render/render_tile.cpp
  src/render/render_tile_local.cpp
  src/render/render_tile_extras_simd.cpp
  src/render/render_tile_extras_scalar.cpp
  src/render/render_image.cpp
  src/api/query.cpp
  src/api/render.cpp
  src/io/io.cpp
)
add_library(lanecast STATIC ${LANECAST_SOURCES})
# The torus kernels alone get the pre-allocation scheduler (src/geometry/torus.hpp, TorusKernels).
# GCC's flags; Clang's scheduler has no such switch and the TU builds without it.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(src/geometry/torus_kernels.cpp PROPERTIES COMPILE_OPTIONS "-fschedule-insns;-fsched-pressure")
endif()
add_library(lanecast::lanecast ALIAS lanecast)
target_link_libraries(lanecast
  PUBLIC lanecast::soa TBB::tbb
  PRIVATE OpenImageIO::OpenImageIO JsonCpp::JsonCpp)
# Effects compiled in (src/scene/effects.hpp): "all", or "local" (Phong, shadows, spot cones
# only: area lights, emission, reflection/refraction and anti-aliasing are compiled out), the
# reference for measuring that an effect a scene does not use costs nothing.
set(LANECAST_EFFECTS "all" CACHE STRING "Effects compiled in: all or local")
set_property(CACHE LANECAST_EFFECTS PROPERTY STRINGS all local)
if(LANECAST_EFFECTS STREQUAL "local")
  target_compile_definitions(lanecast PUBLIC LANECAST_EFFECTS_LOCAL=1)
endif()
target_link_libraries(lanecast PRIVATE assimp::assimp)

# ---- the height map of scenes/heightfield.json: `build/make_terrain scenes/terrain.pgm` rewrites it ----
add_executable(make_terrain scenes/generators/make_terrain.cpp scenes/generators/terrain.cpp)
target_link_libraries(make_terrain PRIVATE lanecast::soa)

# ---- generated benchmark scenes (WORKLOADS.md W2, W3) into the build tree: scenes/bench/ ----
add_executable(make_workloads scenes/generators/make_workloads.cpp scenes/generators/workload_geometry.cpp)
target_link_libraries(make_workloads PRIVATE lanecast::soa)
set(LANECAST_WORKLOAD_DIR ${PROJECT_BINARY_DIR}/scenes/bench)
add_custom_command(
  OUTPUT ${LANECAST_WORKLOAD_DIR}/w2-random-spheres-64k.json ${LANECAST_WORKLOAD_DIR}/w3-icosphere.ply
         ${LANECAST_WORKLOAD_DIR}/w3-icosphere-1.3M.json
  COMMAND make_workloads ${LANECAST_WORKLOAD_DIR}
  DEPENDS make_workloads
  COMMENT "Generating the W2 and W3 benchmark scenes")
add_custom_target(workload_scenes ALL DEPENDS ${LANECAST_WORKLOAD_DIR}/w2-random-spheres-64k.json
  ${LANECAST_WORKLOAD_DIR}/w3-icosphere.ply ${LANECAST_WORKLOAD_DIR}/w3-icosphere-1.3M.json)

# ---- the command-line renderer --------------------------------------------------------------
set(LANECAST_CLI_SOURCES
  src/cli/main.cpp
  src/cli/trace_rays.cpp
  src/accuracy/report.cpp
)
if(LANECAST_CLI_SOURCES)
  add_executable(lanecast_cli ${LANECAST_CLI_SOURCES})
  set_target_properties(lanecast_cli PROPERTIES OUTPUT_NAME lanecast)
  target_link_libraries(lanecast_cli PRIVATE lanecast::lanecast CLI11::CLI11 JsonCpp::JsonCpp)
endif()

# ---- tests ----------------------------------------------------------------------------------
if(LANECAST_BUILD_TESTS)
  find_package(doctest REQUIRED CONFIG)
  enable_testing()
  set(LANECAST_TEST_SOURCES
    tests/main.cpp
    tests/test_render.cpp
    tests/test_effects.cpp
    tests/test_quadric.cpp
    tests/test_torus.cpp
    tests/test_polygon.cpp
    tests/test_prism.cpp
    tests/test_lathe.cpp
    tests/test_transform.cpp
    tests/test_tessellate.cpp
    tests/test_csg.cpp
    tests/test_blob.cpp
    tests/test_bvh.cpp
    tests/test_image_output.cpp
    tests/test_mesh_import.cpp
    tests/test_workloads.cpp
    tests/test_api_query.cpp
    scenes/generators/workload_geometry.cpp
    scenes/generators/terrain.cpp
    tests/test_scene.cpp
    tests/test_validate.cpp
    tests/test_budget.cpp
    tests/test_sphere.cpp
    tests/test_plane.cpp
    tests/test_triangle.cpp
    tests/test_phong.cpp
    tests/test_lights.cpp
    tests/test_lanes.cpp
    tests/test_api_scene.cpp
    tests/test_api_render.cpp
    tests/test_api_trace.cpp
    src/cli/trace_rays.cpp
  )
  add_executable(lanecast_tests ${LANECAST_TEST_SOURCES})
  target_link_libraries(lanecast_tests PRIVATE lanecast::lanecast doctest::doctest)
  target_compile_definitions(lanecast_tests PRIVATE
    LANECAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  include(doctest)
  # The tests run under a fixed memory budget (src/scene/budget.hpp), not half of whatever
  # machine runs them, so the bad scenes over the budget fail at the same element everywhere.
  set(LANECAST_TEST_ENVIRONMENT "LANECAST_MAX_MEMORY=1G")
  doctest_discover_tests(lanecast_tests PROPERTIES ENVIRONMENT "${LANECAST_TEST_ENVIRONMENT}")
  # W1-W4 checksum tests read the generated W2/W3 scenes.
  target_compile_definitions(lanecast_tests PRIVATE LANECAST_WORKLOAD_DIR="${LANECAST_WORKLOAD_DIR}")
  add_dependencies(lanecast_tests workload_scenes)
  if(TARGET lanecast_cli)
    add_test(NAME cli.errors_outputs_and_statistics
             COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/test_cli.sh $<TARGET_FILE:lanecast_cli> ${PROJECT_SOURCE_DIR})
    add_test(NAME cli.outputs_never_lose_data
             COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/test_outputs.sh $<TARGET_FILE:lanecast_cli> ${PROJECT_SOURCE_DIR})
    add_test(NAME cli.bounded_inputs
             COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/test_inputs.sh $<TARGET_FILE:lanecast_cli> ${PROJECT_SOURCE_DIR})
    set_tests_properties(cli.errors_outputs_and_statistics cli.outputs_never_lose_data cli.bounded_inputs
                         PROPERTIES ENVIRONMENT "${LANECAST_TEST_ENVIRONMENT}")
  endif()
endif()

# ---- hard-case accuracy suite (issue 5): ctest -L hard runs it alone --------------------------
if(LANECAST_BUILD_TESTS)
  set(LANECAST_HARD_TEST_SOURCES
    tests/main.cpp
    tests/hard/test_hard_sphere.cpp
    tests/hard/test_hard_triangle.cpp
    tests/hard/test_hard_offset.cpp
    tests/hard/test_hard_nonfinite.cpp
    tests/hard/test_determinism.cpp
    tests/hard/test_hard_quadric_torus.cpp
  )
  add_executable(lanecast_hard_tests ${LANECAST_HARD_TEST_SOURCES})
  target_link_libraries(lanecast_hard_tests PRIVATE lanecast::lanecast doctest::doctest)
  target_compile_definitions(lanecast_hard_tests PRIVATE LANECAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  doctest_discover_tests(lanecast_hard_tests TEST_PREFIX "hard: " PROPERTIES LABELS hard)
endif()

# ---- benchmarks -----------------------------------------------------------------------------
if(LANECAST_BUILD_BENCH)
  find_package(benchmark REQUIRED CONFIG)
  # BVH build and traversal on W1-W4 (bench/bench_bvh.cpp).
  add_executable(bench_bvh bench/bench_bvh.cpp)
  target_link_libraries(bench_bvh PRIVATE lanecast::lanecast benchmark::benchmark)
  target_compile_definitions(bench_bvh PRIVATE LANECAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LANECAST_WORKLOAD_DIR="${LANECAST_WORKLOAD_DIR}")
  add_dependencies(bench_bvh workload_scenes)
  # Embree side by side (bench/bench_embree.cpp), only where libembree-dev is installed.
  find_package(embree 3 CONFIG QUIET)
  if(embree_FOUND)
    add_executable(bench_embree bench/bench_embree.cpp)
    target_link_libraries(bench_embree PRIVATE lanecast::lanecast embree)
    target_compile_definitions(bench_embree PRIVATE LANECAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      LANECAST_WORKLOAD_DIR="${LANECAST_WORKLOAD_DIR}")
    add_dependencies(bench_embree workload_scenes)
  endif()
  # The public stream queries vs the internal tracers, and Embree's stream API where found.
  add_executable(bench_stream bench/bench_stream.cpp)
  target_link_libraries(bench_stream PRIVATE lanecast::lanecast benchmark::benchmark)
  target_compile_definitions(bench_stream PRIVATE LANECAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LANECAST_WORKLOAD_DIR="${LANECAST_WORKLOAD_DIR}")
  if(embree_FOUND)
    target_link_libraries(bench_stream PRIVATE embree)
    target_compile_definitions(bench_stream PRIVATE LANECAST_HAVE_EMBREE=1)
  endif()
  add_dependencies(bench_stream workload_scenes)
  add_executable(bench_frames bench/bench_frames.cpp)
  target_link_libraries(bench_frames PRIVATE lanecast::lanecast benchmark::benchmark)
  target_compile_definitions(bench_frames PRIVATE LANECAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(LANECAST_BENCH_KERNEL_SOURCES
    bench/bench_kernels.cpp
  )
  if(LANECAST_BENCH_KERNEL_SOURCES)
    add_executable(bench_kernels ${LANECAST_BENCH_KERNEL_SOURCES})
    target_link_libraries(bench_kernels PRIVATE lanecast::lanecast benchmark::benchmark)
  endif()
  # bench_shapes: quadric, torus, polygon and prism kernels, scalar vs SIMD, each quartic solver (own main).
  add_executable(bench_shapes bench/bench_quadric.cpp)
  target_link_libraries(bench_shapes PRIVATE lanecast::lanecast benchmark::benchmark)
  # bench_shapes instantiates every kernel for float, double and floatv in one translation unit.
  # With GCC's default unit-growth limit that TU runs out of inlining budget, and which helpers
  # stay out of line then depends on the size and order of everything else in it: on 2026-12-17
  # the scalar torus, prism and lathe kernels called their small helpers (torus_g, apply_rows,
  # Quartic::d1) and ran 25-40 % slower than inlined, which inflated their SIMD/scalar ratios
  # (the floatv instantiations were inlined). With a larger budget every instantiation is inlined
  # as in a program that uses only that kernel; the floatv and quadric timings do not change.
  # (bench_kernels is left at the default: there the larger budget made every entry slower.)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")  # GCC's inliner parameters
    target_compile_options(bench_shapes PRIVATE --param=inline-unit-growth=300 --param=large-function-growth=300)
  endif()
endif()

# ---- libFuzzer harnesses (tests/fuzz/README.md; .ci/fuzz.sh builds and runs them) -------------
if(LANECAST_FUZZ)
  foreach(_harness fuzz_scene fuzz_mesh fuzz_height_map)
    add_executable(${_harness} tests/fuzz/${_harness}.cpp)
    target_link_libraries(${_harness} PRIVATE lanecast::lanecast)
    target_link_options(${_harness} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
