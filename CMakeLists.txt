# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.25)
# The build type when none is given: Release, on the first configure of a top-level build only
# (a project that embeds lanecast with add_subdirectory has created the cache entry already).
set(CMAKE_BUILD_TYPE_INIT Release)
# The one place the version is defined: include/lanecast/version.hpp and lanecast.pc come from it.
project(lanecast VERSION 0.1.0 DESCRIPTION "A data-oriented SIMD ray caster" LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(cmake/LanecastDependencyFixes.cmake)

# lanecast's own targets: C++20 without extensions. Consumers get cxx_std_20 through
# target_compile_features(lanecast PUBLIC) and keep their own standard otherwise.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(BUILD_SHARED_LIBS "Build lanecast, lanecast_io and lanecast_scene_json as shared libraries" OFF)
# Everything beyond the libraries defaults to ON only when lanecast is the top-level project, so
# a project that embeds it builds none of it.
option(LANECAST_BUILD_CLI "Build the lanecast command-line renderer" ${PROJECT_IS_TOP_LEVEL})
option(LANECAST_BUILD_TESTS "Build the doctest suite and the ctest tests" ${PROJECT_IS_TOP_LEVEL})
option(LANECAST_BUILD_BENCH "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(LANECAST_BUILD_GENERATORS "Build the scene generators and the benchmark scenes" ${PROJECT_IS_TOP_LEVEL})
option(LANECAST_INSTALL "Install the libraries, headers, package files (and the CLI)" ${PROJECT_IS_TOP_LEVEL})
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
# The tests and benchmarks exercise internals (src/, soa/); the bench scenes come from a generator.
if(LANECAST_BUILD_TESTS OR LANECAST_BUILD_BENCH)
  set(LANECAST_BUILD_GENERATORS ON)
endif()

# ---- dependencies: Debian 12 packages (setup.sh installs them) ------------------------------------
# The core needs xsimd (headers, internal only) and oneTBB; io libpng, libdeflate and assimp, and its module
# liblanecast_oiio.so OpenImageIO (src/io/oiio_module.hpp: loaded on first use); the JSON loader
# JsonCpp; the CLI CLI11; tests doctest, benchmarks Google Benchmark.
# cmake/LanecastDependencyFixes.cmake repairs Debian's xsimd and OpenImageIO packages.
find_package(xsimd 8.1 REQUIRED CONFIG)
lanecast_fix_xsimd()
find_package(TBB REQUIRED CONFIG)
find_package(OpenImageIO REQUIRED CONFIG)
lanecast_fix_openimageio()
find_package(assimp REQUIRED CONFIG)  # mesh import (src/io/mesh_import.cpp)
find_package(PNG REQUIRED)            # PNG output (src/io/png_output.cpp)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)  # PNG's deflate stream
find_package(jsoncpp REQUIRED CONFIG)

# ---- the flags the bitwise scalar == SIMD contract depends on ---------------------------------
# The baseline is x86-64-v3 (AVX2 + FMA, 8 lanes). LANECAST_TARGET_SOURCES (below) are compiled
# once more for x86-64-v4 (AVX-512, 16 lanes) in namespace lanecast::avx512, and the process picks
# its copy at run time (src/platform/cpu.hpp); LANECAST_AVX512=OFF builds the baseline alone.
option(LANECAST_AVX512 "Also compile the kernels, traversal and tile renderer for AVX-512, chosen at run time" ON)
# Programs compiled wholly for x86-64-v4 (the 16-lane kernel tests and benchmarks) are built only
# where the build machine runs them.
if(LANECAST_AVX512 AND (LANECAST_BUILD_TESTS OR LANECAST_BUILD_BENCH))
  include(CheckCXXSourceRuns)
  check_cxx_source_runs("int main() { __builtin_cpu_init(); return __builtin_cpu_supports(\"avx512f\") &&
    __builtin_cpu_supports(\"avx512bw\") && __builtin_cpu_supports(\"avx512dq\") &&
    __builtin_cpu_supports(\"avx512vl\") ? 0 : 1; }" LANECAST_BUILD_MACHINE_HAS_AVX512)
endif()
# Effects compiled in (src/shading/effects.hpp): "all", or "local" (Phong, shadows, spot cones
# only: area lights, emission, reflection/refraction and anti-aliasing are compiled out), the
# reference for measuring that an effect a scene does not use costs nothing.
set(LANECAST_EFFECTS "all" CACHE STRING "Effects compiled in: all or local")
set_property(CACHE LANECAST_EFFECTS PROPERTY STRINGS all local)

# lanecast_internal: what lanecast's own sources, tests, benchmarks and generators compile
# with: the repository root on the include path (soa/, src/), the ISA and floating-point
# flags, warnings, xsimd. Never installed and never reaches a consumer: the libraries link it
# PRIVATE through $<BUILD_INTERFACE>, so a consumer's sources keep their own flags.
# A target with the property LANECAST_AVX512_COPY is compiled for x86-64-v4 with
# LANECAST_TARGET=avx512 (src/platform/target.hpp), every other for the baseline with avx2.
add_library(lanecast_internal INTERFACE)
target_include_directories(lanecast_internal INTERFACE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include
  ${PROJECT_BINARY_DIR}/include)
target_compile_options(lanecast_internal INTERFACE
  # never -march=native: the instruction sets are chosen at run time, not by the build machine
  -march=$<IF:$<BOOL:$<TARGET_PROPERTY:LANECAST_AVX512_COPY>>,x86-64-v4,x86-64-v3>
  -ffp-contract=off     # no silent a*b+c fusion: scalar and SIMD lanes round identically
  -Wall -Wextra -Wpedantic -Wshadow)
target_compile_features(lanecast_internal INTERFACE cxx_std_20)
target_link_libraries(lanecast_internal INTERFACE xsimd TBB::tbb)
target_compile_definitions(lanecast_internal INTERFACE
  LANECAST_TARGET=$<IF:$<BOOL:$<TARGET_PROPERTY:LANECAST_AVX512_COPY>>,avx512,avx2>
  $<$<BOOL:${LANECAST_AVX512}>:LANECAST_AVX512_TARGET=1>)
if(LANECAST_EFFECTS STREQUAL "local")
  target_compile_definitions(lanecast_internal INTERFACE LANECAST_EFFECTS_LOCAL=1)
endif()

# The generated public header: the version (project(VERSION) above).
configure_file(include/lanecast/version.hpp.in ${PROJECT_BINARY_DIR}/include/lanecast/version.hpp @ONLY)

# ---- the libraries: lanecast (core), lanecast_io, lanecast_scene_json --------------------------
# Each is compiled once, as an OBJECT library with hidden visibility (only LANECAST_API,
# include/lanecast/export.hpp, is exported from a shared build). The installed library is made
# of those objects; lanecast's own tests, CLI, benchmarks and fuzzers link the objects directly
# (lanecast_link_internal below), as they use internals a shared library does not export.
function(lanecast_add_component name alias)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "SOURCES;PUBLIC;PRIVATE")
  add_library(${name}_objects OBJECT ${arg_SOURCES})
  set_target_properties(${name}_objects PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  if(BUILD_SHARED_LIBS)  # else CMAKE_POSITION_INDEPENDENT_CODE decides, as for any library
    set_target_properties(${name}_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
  # The objects see the other components' headers through lanecast_internal; their own
  # third-party dependencies pass on to whatever links the objects.
  set(_third_party ${arg_PUBLIC} ${arg_PRIVATE})
  list(FILTER _third_party EXCLUDE REGEX "^lanecast::")
  target_link_libraries(${name}_objects PUBLIC lanecast_internal ${_third_party})
  add_library(${name} $<TARGET_OBJECTS:${name}_objects>)
  add_library(${alias} ALIAS ${name})
  string(REPLACE "lanecast::" "" _export_name "${alias}")
  set_target_properties(${name} PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
    EXPORT_NAME ${_export_name})
  target_compile_features(${name} PUBLIC cxx_std_20)
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${name} PUBLIC ${arg_PUBLIC} PRIVATE ${arg_PRIVATE})
  # A shared library must resolve every symbol it uses, so a missing export (LANECAST_API,
  # LANECAST_INTERNAL_API) fails here, not in a consumer's link. (Sanitizer runtimes resolve
  # their symbols only in the executable.)
  if(BUILD_SHARED_LIBS AND CMAKE_SYSTEM_NAME STREQUAL "Linux" AND NOT LANECAST_FUZZ)
    target_link_options(${name} PRIVATE LINKER:--no-undefined)
  endif()
endfunction()

# The core: every src/api/*.cpp but the JSON loader's, and no OpenImageIO, assimp, JsonCpp or
# CLI11. It links oneTBB privately (a static lanecast passes it on to the final link only).
file(GLOB LANECAST_API_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/api/*.cpp)
list(REMOVE_ITEM LANECAST_API_SOURCES ${PROJECT_SOURCE_DIR}/src/api/scene_json.cpp
  ${PROJECT_SOURCE_DIR}/src/api/query_kernels.cpp)
# The shape bindings (src/shapes/binding.hpp): checks and compile steps in the core, the
# scene-format parsers (*_format.cpp) in the JSON component; a new shape needs no line here.
file(GLOB LANECAST_SHAPE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/shapes/*.cpp)
set(LANECAST_SHAPE_FORMAT_SOURCES ${LANECAST_SHAPE_SOURCES})
list(FILTER LANECAST_SHAPE_SOURCES EXCLUDE REGEX "_format\\.cpp$")
list(FILTER LANECAST_SHAPE_FORMAT_SOURCES INCLUDE REGEX "_format\\.cpp$")
# The per-target sources: the kernels' out-of-line instances, the stream tracers, the tile
# renderer's SIMD instantiations and the dispatch tables (src/render/render_kernels.hpp,
# src/api/query_kernels.hpp). Each is compiled for the baseline into lanecast::avx2 and, with
# LANECAST_AVX512, for x86-64-v4 into lanecast::avx512 (docs/design.md, "One binary, two
# instruction sets").
set(LANECAST_TARGET_SOURCES
  src/geometry/torus_kernels.cpp
  src/render/trace.cpp
  src/render/render_tile_local.cpp
  src/render/render_tile_extras_simd.cpp
  src/render/render_kernels.cpp
  src/api/query_kernels.cpp
)
set(LANECAST_SOURCES
  ${LANECAST_TARGET_SOURCES}
  src/geometry/accuracy.cpp
  src/platform/cpu.cpp
  src/platform/page_buffer.cpp
  src/shading/effects.cpp
  src/scene/compile.cpp
  src/scene/budget.cpp
  src/scene/validate.cpp
  src/scene/acceleration.cpp
  src/accel/bvh_build.cpp
  src/geometry/tessellate.cpp
  src/geometry/blob_build.cpp
  src/geometry/patch_build.cpp
  src/geometry/heightfield_build.cpp
  src/geometry/spline_prism_build.cpp
  src/geometry/lathe_spline_build.cpp
  src/geometry/sphere_sweep_build.cpp
  src/render/camera.cpp
  src/render/trace_workload.cpp
  src/render/render_tile.cpp
  src/render/render_tile_scalar.cpp
  src/render/render_image.cpp
  ${LANECAST_API_SOURCES}
  ${LANECAST_SHAPE_SOURCES}
)
# The avx512 copy of the per-target sources, made into one object whose every symbol outside
# lanecast::avx512 is renamed (cmake/isolate_target.sh says why): the library and every program
# of the build link it (LANECAST_TARGET_OBJECTS), never the raw objects.
set(LANECAST_TARGET_OBJECTS "")
if(LANECAST_AVX512)
  add_library(lanecast_avx512_objects OBJECT ${LANECAST_TARGET_SOURCES})
  set_target_properties(lanecast_avx512_objects PROPERTIES LANECAST_AVX512_COPY ON
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  if(BUILD_SHARED_LIBS)
    set_target_properties(lanecast_avx512_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
  target_link_libraries(lanecast_avx512_objects PRIVATE lanecast_internal)
  # GNU binutils whatever the compiler (lld has no --force-group-allocation; the script reads
  # GNU readelf's and nm's output formats).
  find_program(LANECAST_LD_BFD NAMES ld.bfd REQUIRED)
  foreach(_tool nm objcopy objdump readelf)
    string(TOUPPER ${_tool} _var)
    find_program(LANECAST_GNU_${_var} NAMES x86_64-linux-gnu-${_tool} ${_tool} REQUIRED)
  endforeach()
  set(LANECAST_TARGET_OBJECTS ${PROJECT_BINARY_DIR}/lanecast_avx512.o)
  add_custom_command(OUTPUT ${LANECAST_TARGET_OBJECTS}
    COMMAND bash ${PROJECT_SOURCE_DIR}/cmake/isolate_target.sh ${LANECAST_TARGET_OBJECTS} avx512
            ${LANECAST_LD_BFD} ${LANECAST_GNU_NM} ${LANECAST_GNU_OBJCOPY} ${LANECAST_GNU_OBJDUMP} ${LANECAST_GNU_READELF}
            $<TARGET_OBJECTS:lanecast_avx512_objects>
    DEPENDS lanecast_avx512_objects $<TARGET_OBJECTS:lanecast_avx512_objects> ${PROJECT_SOURCE_DIR}/cmake/isolate_target.sh
    COMMAND_EXPAND_LISTS
    COMMENT "Isolating the avx512 copy of the per-target sources")
  set_source_files_properties(${LANECAST_TARGET_OBJECTS} PROPERTIES EXTERNAL_OBJECT ON GENERATED ON)
endif()
lanecast_add_component(lanecast lanecast::lanecast SOURCES ${LANECAST_SOURCES} PRIVATE TBB::tbb)
target_sources(lanecast PRIVATE ${LANECAST_TARGET_OBJECTS})
# The torus kernels alone get the pre-allocation scheduler (src/geometry/torus.hpp, TorusKernels).
# GCC's flags; Clang's scheduler has no such switch and the TU builds without it.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(src/geometry/torus_kernels.cpp PROPERTIES COMPILE_OPTIONS "-fschedule-insns;-fsched-pressure")
endif()

# Images and meshes: reading and writing files. PNG output is libpng's; every other image format
# is OpenImageIO's, in the module liblanecast_oiio.so that lanecast_io opens on first use
# (src/io/oiio_module.hpp), so a program that writes PNG never loads OpenImageIO's ~260 libraries.
set(LANECAST_IO_SOURCES
  src/io/mesh_import.cpp
  src/io/image_input.cpp
  src/io/image_output.cpp
  src/io/png_output.cpp
  src/io/oiio_loader.cpp
  src/io/output_file.cpp
  src/io/io.cpp
)
lanecast_add_component(lanecast_io lanecast::io SOURCES ${LANECAST_IO_SOURCES}
  PUBLIC lanecast::lanecast PRIVATE PNG::PNG PkgConfig::LIBDEFLATE assimp::assimp ${CMAKE_DL_LIBS})
add_library(lanecast_oiio MODULE src/io/oiio_module.cpp)
target_link_libraries(lanecast_oiio PRIVATE lanecast_internal OpenImageIO::OpenImageIO)
set_target_properties(lanecast_oiio PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})  # beside the programs and libraries that load it
set_source_files_properties(src/io/oiio_loader.cpp PROPERTIES COMPILE_DEFINITIONS
  "LANECAST_OIIO_MODULE_NAME=\"$<TARGET_FILE_NAME:lanecast_oiio>\";LANECAST_INSTALL_LIBDIR=\"${CMAKE_INSTALL_LIBDIR}\";LANECAST_INSTALL_FULL_LIBDIR=\"${CMAKE_INSTALL_FULL_LIBDIR}\"")
add_dependencies(lanecast_io_objects lanecast_oiio)

# The JSON scene format.
set(LANECAST_SCENE_JSON_SOURCES src/scene/load_scene.cpp src/scene/object_types.cpp src/scene/json_strict_scan.cpp
  src/scene/scene_lights.cpp src/scene/scene_sections.cpp ${LANECAST_SHAPE_FORMAT_SOURCES})
if(EXISTS ${PROJECT_SOURCE_DIR}/src/api/scene_json.cpp)
  list(APPEND LANECAST_SCENE_JSON_SOURCES src/api/scene_json.cpp)
endif()
lanecast_add_component(lanecast_scene_json lanecast::scene_json SOURCES ${LANECAST_SCENE_JSON_SOURCES}
  PUBLIC lanecast::lanecast PRIVATE lanecast::io JsonCpp::JsonCpp)

# lanecast_link_internal(TARGET): TARGET is one of lanecast's own programs (tests, CLI,
# benchmarks, fuzzers): it links every component's objects and the internal flags.
function(lanecast_link_internal target)
  target_link_libraries(${target} PRIVATE lanecast_internal lanecast_objects lanecast_io_objects
    lanecast_scene_json_objects)
  target_sources(${target} PRIVATE ${LANECAST_TARGET_OBJECTS})
endfunction()

if(LANECAST_BUILD_GENERATORS)
# ---- the height map of scenes/heightfield.json: `build/make_terrain scenes/terrain.pgm` rewrites it ----
add_executable(make_terrain scenes/generators/make_terrain.cpp scenes/generators/terrain.cpp)
target_link_libraries(make_terrain PRIVATE lanecast_internal)

# ---- generated benchmark scenes (docs/workloads.md W2, W3) into the build tree: scenes/bench/ ----
add_executable(make_workloads scenes/generators/make_workloads.cpp scenes/generators/workload_geometry.cpp)
target_link_libraries(make_workloads PRIVATE lanecast_internal)
set(LANECAST_WORKLOAD_DIR ${PROJECT_BINARY_DIR}/scenes/bench)
add_custom_command(
  OUTPUT ${LANECAST_WORKLOAD_DIR}/w2-random-spheres-64k.json ${LANECAST_WORKLOAD_DIR}/w3-icosphere.ply
         ${LANECAST_WORKLOAD_DIR}/w3-icosphere-1.3M.json
  COMMAND make_workloads ${LANECAST_WORKLOAD_DIR}
  DEPENDS make_workloads
  COMMENT "Generating the W2 and W3 benchmark scenes")
add_custom_target(workload_scenes ALL DEPENDS ${LANECAST_WORKLOAD_DIR}/w2-random-spheres-64k.json
  ${LANECAST_WORKLOAD_DIR}/w3-icosphere.ply ${LANECAST_WORKLOAD_DIR}/w3-icosphere-1.3M.json)
# The large height field (scenes/generators/heightfield-large.json.in, copied as heightfield-large.json) beside its 4096 x 4096 map.
set(LANECAST_GENERATED_SCENE_DIR ${PROJECT_BINARY_DIR}/scenes)
add_custom_command(
  OUTPUT ${LANECAST_GENERATED_SCENE_DIR}/heightfield-large.pgm ${LANECAST_GENERATED_SCENE_DIR}/heightfield-large.json
  COMMAND ${CMAKE_COMMAND} -E make_directory ${LANECAST_GENERATED_SCENE_DIR}
  COMMAND make_terrain ${LANECAST_GENERATED_SCENE_DIR}/heightfield-large.pgm 4096
  COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/scenes/generators/heightfield-large.json.in
          ${LANECAST_GENERATED_SCENE_DIR}/heightfield-large.json
  DEPENDS make_terrain ${PROJECT_SOURCE_DIR}/scenes/generators/heightfield-large.json.in
  COMMENT "Generating the large height field scene (4096 x 4096)")
add_custom_target(heightfield_large_scene ALL DEPENDS ${LANECAST_GENERATED_SCENE_DIR}/heightfield-large.pgm
  ${LANECAST_GENERATED_SCENE_DIR}/heightfield-large.json)
# A cube with 1,000 spheres subtracted and a ball with an inverse union of 400 (scenes/generators/make_csg_cheese.cpp).
add_executable(make_csg_cheese scenes/generators/make_csg_cheese.cpp)
add_custom_command(
  OUTPUT ${LANECAST_GENERATED_SCENE_DIR}/csg-cheese.json
  COMMAND ${CMAKE_COMMAND} -E make_directory ${LANECAST_GENERATED_SCENE_DIR}
  COMMAND make_csg_cheese ${LANECAST_GENERATED_SCENE_DIR}/csg-cheese.json
  DEPENDS make_csg_cheese
  COMMENT "Generating the large CSG scene (1,000 spheres from a cube)")
add_custom_target(csg_cheese_scene ALL DEPENDS ${LANECAST_GENERATED_SCENE_DIR}/csg-cheese.json)
endif()

# ---- the command-line renderer --------------------------------------------------------------
# The statistics (src/cli/statistics.cpp: RunStats as JSON) belong to the CLI, not the core.
set(LANECAST_CLI_SOURCES
  src/cli/cpu_guard.cpp
  src/cli/main.cpp
  src/cli/trace_rays.cpp
  tools/accuracy_report/report.cpp
  tools/accuracy_report/kernel_rows.cpp
  tools/accuracy_report/quadric_torus_rows.cpp
  tools/accuracy_report/poly_rows.cpp
  tools/accuracy_report/patch_rows.cpp
  tools/accuracy_report/image_rows.cpp
  src/cli/statistics.cpp
)
# The accuracy report's ray sets round every value to float once (`double(float(x))`) so the float
# and double kernels see the same rays; GCC 12's basic-block vectorizer drops some of those
# roundings, so these sources are built without it (the report checks its sets and stops if a
# rounding is lost: tools/accuracy_report/common.hpp, require_widened).
set_source_files_properties(tools/accuracy_report/report.cpp tools/accuracy_report/kernel_rows.cpp
  tools/accuracy_report/quadric_torus_rows.cpp tools/accuracy_report/poly_rows.cpp tools/accuracy_report/patch_rows.cpp
  tools/accuracy_report/image_rows.cpp
  PROPERTIES COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:-fno-tree-slp-vectorize>")
# The CPU check runs before any code compiled for the baseline (x86-64-v3), so it is compiled for
# x86-64 (the last -march wins).
set_source_files_properties(src/cli/cpu_guard.cpp PROPERTIES COMPILE_OPTIONS "-march=x86-64")
if(LANECAST_BUILD_CLI)
  find_package(CLI11 REQUIRED CONFIG)
  add_executable(lanecast_cli ${LANECAST_CLI_SOURCES})
  set_target_properties(lanecast_cli PROPERTIES OUTPUT_NAME lanecast)
  lanecast_link_internal(lanecast_cli)
  target_link_libraries(lanecast_cli PRIVATE CLI11::CLI11 JsonCpp::JsonCpp)
endif()

# ---- tests ----------------------------------------------------------------------------------
if(LANECAST_BUILD_TESTS)
  find_package(doctest REQUIRED CONFIG)
  enable_testing()
  set(LANECAST_TEST_SOURCES
    tests/main.cpp
    tests/test_render.cpp
    tests/test_effects.cpp
    tests/test_glass.cpp
    tests/test_quadric.cpp
    tests/test_torus.cpp
    tests/test_polygon.cpp
    tests/test_prism.cpp
    tests/test_spline_prism.cpp
    tests/test_lathe.cpp
    tests/test_lathe_spline.cpp
    tests/test_transform.cpp
    tests/test_tessellate.cpp
    tests/test_csg.cpp
    tests/test_blob.cpp
    tests/test_patch.cpp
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
    tests/test_disc.cpp
    tests/test_capped.cpp
    tests/test_heightfield.cpp
    tests/test_heightfield_large.cpp
    tests/test_sor.cpp
    tests/test_sphere_sweep.cpp
    tests/test_poly.cpp
    tests/test_png.cpp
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
  lanecast_link_internal(lanecast_tests)
  target_link_libraries(lanecast_tests PRIVATE doctest::doctest PNG::PNG)
  target_compile_definitions(lanecast_tests PRIVATE
    LANECAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}" LANECAST_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(LANECAST_BUILD_GENERATORS)  # the generated scenes the tests render (build/scenes/)
    target_compile_definitions(lanecast_tests PRIVATE LANECAST_GENERATED_SCENES=1)
    add_dependencies(lanecast_tests heightfield_large_scene csg_cheese_scene)
  endif()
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
    # A sanitizer build is not emulated: an AddressSanitizer binary does not run under qemu-user.
    add_test(NAME cli.older_cpus
             COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/test_cpu_levels.sh $<TARGET_FILE:lanecast_cli> ${PROJECT_SOURCE_DIR}
                     $<$<BOOL:${LANECAST_FUZZ}>:--no-emulation>)
    set_tests_properties(cli.errors_outputs_and_statistics cli.outputs_never_lose_data cli.bounded_inputs cli.older_cpus
                         PROPERTIES ENVIRONMENT "${LANECAST_TEST_ENVIRONMENT}")
  endif()
  # The Kind contract (src/geometry/kind.hpp): a kind missing a member does not register, and the
  # build error names the member; missing_0 is the complete kind, which must build.
  foreach(_missing 0 1 2 3)
    add_library(kind_contract_${_missing} OBJECT EXCLUDE_FROM_ALL tests/compile_fail/kind_contract.cpp)
    target_link_libraries(kind_contract_${_missing} PRIVATE lanecast_internal)
    target_compile_definitions(kind_contract_${_missing} PRIVATE LANECAST_KIND_MISSING=${_missing})
    add_test(NAME kind_contract.missing_${_missing}
             COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target kind_contract_${_missing})
  endforeach()
  set_tests_properties(kind_contract.missing_1 PROPERTIES PASS_REGULAR_EXPRESSION "primitive kind: needs .using Table")
  set_tests_properties(kind_contract.missing_2 PROPERTIES PASS_REGULAR_EXPRESSION "static Vec3<V> normal")
  set_tests_properties(kind_contract.missing_3 PROPERTIES PASS_REGULAR_EXPRESSION "bounded = true needs .static Bounds3f bounds")
  add_test(NAME license.spdx_lines COMMAND bash ${PROJECT_SOURCE_DIR}/tests/check_spdx.sh ${PROJECT_SOURCE_DIR})
  # Includes flow one way through the layers (the table in tests/check_includes.sh).
  add_test(NAME layers.includes_flow_one_way COMMAND bash ${PROJECT_SOURCE_DIR}/tests/check_includes.sh ${PROJECT_SOURCE_DIR})
  # The installed package from outside (tests/consumer/run.sh): every public header alone
  # without AVX flags, and tests/consumer/main.cpp built with find_package and with pkg-config
  # by this build's compiler. A sanitizer build's static libraries need its flags at that link.
  if(LANECAST_INSTALL)
    set(_consumer_flags "")
    if(LANECAST_FUZZ)
      set(_consumer_flags "-fsanitize=address,undefined")
    endif()
    foreach(_mode headers find_package pkg_config)
      add_test(NAME consumer.${_mode}
               COMMAND bash ${PROJECT_SOURCE_DIR}/tests/consumer/run.sh ${_mode} ${PROJECT_BINARY_DIR}
                       ${PROJECT_SOURCE_DIR} ${CMAKE_CXX_COMPILER} "${_consumer_flags}")
      set_tests_properties(consumer.${_mode} PROPERTIES ENVIRONMENT "${LANECAST_TEST_ENVIRONMENT}")
    endforeach()
  endif()
endif()

# ---- the kernel tests at 16 lanes: the avx512 copy of the per-target sources, tested raw ------
# The kernel tests once more, compiled for x86-64-v4, so every lane-typed test also runs at 16
# lanes (tests/lane_types.hpp: floatv16, floatv16_pair). They link the avx512 objects as compiled
# (not isolated: their own 16-lane calls must reach the avx512 instances), so the program runs
# only on an AVX-512 CPU: it is built where the build machine has one (ctest: "avx512: ...").
if(LANECAST_BUILD_TESTS AND LANECAST_AVX512)
  if(LANECAST_BUILD_MACHINE_HAS_AVX512)
    add_executable(lanecast_tests_avx512 tests/main.cpp
      tests/test_lanes.cpp tests/test_sphere.cpp tests/test_plane.cpp tests/test_disc.cpp tests/test_capped.cpp tests/test_heightfield.cpp tests/test_sor.cpp tests/test_sphere_sweep.cpp tests/test_triangle.cpp
      tests/test_quadric.cpp tests/test_torus.cpp tests/test_polygon.cpp tests/test_prism.cpp tests/test_spline_prism.cpp tests/test_lathe.cpp tests/test_lathe_spline.cpp
      tests/test_csg.cpp tests/test_blob.cpp tests/test_patch.cpp tests/test_bvh.cpp tests/test_tessellate.cpp tests/test_phong.cpp
      tests/test_lights.cpp scenes/generators/terrain.cpp)
    set_target_properties(lanecast_tests_avx512 PROPERTIES LANECAST_AVX512_COPY ON)
    target_link_libraries(lanecast_tests_avx512 PRIVATE lanecast_internal lanecast_objects lanecast_io_objects
      lanecast_scene_json_objects lanecast_avx512_objects doctest::doctest)
    target_compile_definitions(lanecast_tests_avx512 PRIVATE LANECAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    doctest_discover_tests(lanecast_tests_avx512 TEST_PREFIX "avx512: " PROPERTIES ENVIRONMENT "${LANECAST_TEST_ENVIRONMENT}")
  else()
    message(STATUS "lanecast: this machine has no AVX-512: the 16-lane kernel tests are not built")
  endif()
endif()

# ---- hard-case accuracy suite: ctest -L hard runs it alone ------------------------------------
if(LANECAST_BUILD_TESTS)
  set(LANECAST_HARD_TEST_SOURCES
    tests/main.cpp
    tests/hard/test_hard_sphere.cpp
    tests/hard/test_hard_triangle.cpp
    tests/hard/test_hard_offset.cpp
    tests/hard/test_hard_nonfinite.cpp
    tests/hard/test_determinism.cpp
    tests/hard/test_hard_quadric_torus.cpp
    tests/hard/test_hard_glass.cpp
    tests/hard/test_hard_poly.cpp
    tests/hard/test_hard_blob.cpp
    tests/hard/test_hard_patch.cpp
    tests/hard/test_hard_capped.cpp
    tests/hard/test_hard_heightfield.cpp
    tests/hard/test_hard_sor.cpp
    tests/hard/test_hard_spline_prism.cpp
    tests/hard/test_hard_lathe_spline.cpp
    tests/hard/test_hard_sphere_sweep.cpp
    tests/hard/test_hard_csg.cpp
    scenes/generators/terrain.cpp
  )
  add_executable(lanecast_hard_tests ${LANECAST_HARD_TEST_SOURCES})
  lanecast_link_internal(lanecast_hard_tests)
  target_link_libraries(lanecast_hard_tests PRIVATE doctest::doctest)
  target_compile_definitions(lanecast_hard_tests PRIVATE LANECAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  doctest_discover_tests(lanecast_hard_tests TEST_PREFIX "hard: " PROPERTIES LABELS hard)
endif()

# ---- benchmarks -----------------------------------------------------------------------------
if(LANECAST_BUILD_BENCH)
  find_package(benchmark REQUIRED CONFIG)
  # BVH build and traversal on W1-W4 (bench/bench_bvh.cpp).
  add_executable(bench_bvh bench/bench_bvh.cpp)
  lanecast_link_internal(bench_bvh)
  target_link_libraries(bench_bvh PRIVATE benchmark::benchmark)
  target_compile_definitions(bench_bvh PRIVATE LANECAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LANECAST_WORKLOAD_DIR="${LANECAST_WORKLOAD_DIR}")
  add_dependencies(bench_bvh workload_scenes)
  # Embree side by side (bench/bench_embree.cpp), only where libembree-dev is installed.
  find_package(embree 3 CONFIG QUIET)
  if(embree_FOUND)
    add_executable(bench_embree bench/bench_embree.cpp)
    lanecast_link_internal(bench_embree)
    target_link_libraries(bench_embree PRIVATE embree)
    target_compile_definitions(bench_embree PRIVATE LANECAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      LANECAST_WORKLOAD_DIR="${LANECAST_WORKLOAD_DIR}")
    add_dependencies(bench_embree workload_scenes)
  endif()
  # The public stream queries vs the internal tracers, and Embree's stream API where found.
  add_executable(bench_stream bench/bench_stream.cpp)
  lanecast_link_internal(bench_stream)
  target_link_libraries(bench_stream PRIVATE benchmark::benchmark)
  target_compile_definitions(bench_stream PRIVATE LANECAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LANECAST_WORKLOAD_DIR="${LANECAST_WORKLOAD_DIR}")
  if(embree_FOUND)
    target_link_libraries(bench_stream PRIVATE embree)
    target_compile_definitions(bench_stream PRIVATE LANECAST_HAVE_EMBREE=1)
  endif()
  add_dependencies(bench_stream workload_scenes)
  add_executable(bench_frames bench/bench_frames.cpp)
  lanecast_link_internal(bench_frames)
  target_link_libraries(bench_frames PRIVATE benchmark::benchmark)
  target_compile_definitions(bench_frames PRIVATE LANECAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(LANECAST_BENCH_KERNEL_SOURCES
    bench/bench_kernels.cpp
  )
  if(LANECAST_BENCH_KERNEL_SOURCES)
    add_executable(bench_kernels ${LANECAST_BENCH_KERNEL_SOURCES})
    lanecast_link_internal(bench_kernels)
    target_link_libraries(bench_kernels PRIVATE benchmark::benchmark)
  endif()
  # bench_shapes: quadric, torus, polygon and prism kernels, scalar vs SIMD, each quartic solver (own main).
  add_executable(bench_shapes bench/bench_quadric.cpp)
  lanecast_link_internal(bench_shapes)
  target_link_libraries(bench_shapes PRIVATE benchmark::benchmark)
  # bench_shapes instantiates every kernel for float, double and floatv in one translation unit.
  # With GCC's default unit-growth limit that TU runs out of inlining budget, and which helpers
  # stay out of line then depends on the size and order of everything else in it (the scalar
  # torus, prism and lathe kernels can end up calling their small helpers, which skews their
  # SIMD/scalar ratios). With a larger budget every instantiation is inlined as in a program that
  # uses only that kernel. bench_kernels stays at the default (docs/performance.md, Kernels).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")  # GCC's inliner parameters
    target_compile_options(bench_shapes PRIVATE --param=inline-unit-growth=300 --param=large-function-growth=300)
  endif()
  # The same benchmarks compiled for x86-64-v4, with the 16-lane entries (floatv16, floatv16_pair)
  # beside the others: linked as the 16-lane kernel tests are (see there), run only on AVX-512.
  if(LANECAST_AVX512 AND LANECAST_BUILD_MACHINE_HAS_AVX512)
    add_executable(bench_shapes_avx512 bench/bench_quadric.cpp)
    set_target_properties(bench_shapes_avx512 PROPERTIES LANECAST_AVX512_COPY ON)
    target_link_libraries(bench_shapes_avx512 PRIVATE lanecast_internal lanecast_objects lanecast_io_objects
      lanecast_scene_json_objects lanecast_avx512_objects benchmark::benchmark)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(bench_shapes_avx512 PRIVATE --param=inline-unit-growth=300 --param=large-function-growth=300)
    endif()
  endif()
endif()

# ---- libFuzzer harnesses (tests/fuzz/README.md; .ci/fuzz.sh builds and runs them) -------------
if(LANECAST_FUZZ)
  foreach(_harness fuzz_scene fuzz_mesh fuzz_height_map)
    add_executable(${_harness} tests/fuzz/${_harness}.cpp)
    lanecast_link_internal(${_harness})
    target_link_options(${_harness} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

# ---- install and package: headers, libraries, the CLI, CMake config and pkg-config files -------
# find_package(lanecast CONFIG [COMPONENTS scene_json io]) or pkg-config lanecast
# [lanecast-scene-json lanecast-io]; tests/consumer/ builds a program both ways.
if(LANECAST_INSTALL)
  set(LANECAST_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/lanecast)
  install(DIRECTORY include/lanecast DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
  install(FILES ${PROJECT_BINARY_DIR}/include/lanecast/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lanecast)
  foreach(_component lanecast lanecast_io lanecast_scene_json)
    install(TARGETS ${_component} EXPORT ${_component}Targets
      ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
      LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
      RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
      INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
    install(EXPORT ${_component}Targets NAMESPACE lanecast:: DESTINATION ${LANECAST_CMAKE_DIR})
  endforeach()
  install(TARGETS lanecast_oiio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/lanecast)
  if(TARGET lanecast_cli)
    install(TARGETS lanecast_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
  configure_package_config_file(cmake/lanecastConfig.cmake.in ${PROJECT_BINARY_DIR}/lanecastConfig.cmake
    INSTALL_DESTINATION ${LANECAST_CMAKE_DIR})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/lanecastConfigVersion.cmake
    COMPATIBILITY SameMajorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/lanecastConfig.cmake ${PROJECT_BINARY_DIR}/lanecastConfigVersion.cmake
    cmake/LanecastDependencyFixes.cmake DESTINATION ${LANECAST_CMAKE_DIR})

  # pkg-config: lanecast.pc, lanecast-io.pc, lanecast-scene-json.pc, relocatable (${pcfiledir}).
  # A static library's dependencies are in Requires (a plain `pkg-config --libs` links it); a
  # shared one's in Requires.private (only `--static` needs them).
  file(RELATIVE_PATH LANECAST_PC_TO_PREFIX "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
  string(REGEX REPLACE "/$" "" LANECAST_PC_TO_PREFIX "${LANECAST_PC_TO_PREFIX}")
  foreach(_pc "lanecast|lanecast|The lanecast ray caster: scenes in code, ray-stream queries, rendering||tbb"
              "lanecast-io|lanecast_io|lanecast image and mesh files|lanecast|libpng libdeflate assimp"
              "lanecast-scene-json|lanecast_scene_json|lanecast JSON scene loader|lanecast lanecast-io|jsoncpp")
    string(REPLACE "|" ";" _pc "${_pc}")
    list(GET _pc 0 LANECAST_PC_NAME)
    list(GET _pc 1 LANECAST_PC_LIB)
    list(GET _pc 2 LANECAST_PC_DESCRIPTION)
    list(GET _pc 3 _requires)
    list(GET _pc 4 _deps)
    if(BUILD_SHARED_LIBS)
      set(LANECAST_PC_REQUIRES "Requires: ${_requires}\nRequires.private: ${_deps}")
    else()
      set(LANECAST_PC_REQUIRES "Requires: ${_requires} ${_deps}")
    endif()
    configure_file(cmake/lanecast.pc.in ${PROJECT_BINARY_DIR}/pkgconfig/${LANECAST_PC_NAME}.pc @ONLY)
    install(FILES ${PROJECT_BINARY_DIR}/pkgconfig/${LANECAST_PC_NAME}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
  endforeach()
endif()
