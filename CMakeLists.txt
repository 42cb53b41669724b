# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(lucent VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()

option(LUCENT_NATIVE "Tune for the host's vector instructions (-march=native)" ON)
option(LUCENT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LUCENT_BUILD_TESTS "Build the test suite" ON)
option(LUCENT_FUZZ "Build the libFuzzer targets of the readers (clang only; `make fuzz`)" OFF)

set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wpedantic -Wno-restrict)
# No fused multiply-add contraction: the watertight triangle test relies on a*b - c*d being the
# exact negation of c*d - a*b, which FMA breaks; it also keeps images equal across CPUs.
add_compile_options(-ffp-contract=off)
if(LUCENT_NATIVE)
    add_compile_options(-march=native)
endif()
if(LUCENT_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

if(LUCENT_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "LUCENT_FUZZ needs clang (CXX=clang++): libFuzzer is part of it")
    endif()
    # Everything gets coverage counters and sanitizers; only the fuzz targets link libFuzzer's main.
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                        -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(tinyobjloader CONFIG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(assimp CONFIG REQUIRED)
# Debian 12's Imath config lists a Python module (libPyImath) that the -dev package does not
# ship; CMake prints a note about it, which is harmless: Lucent uses only the C++ libraries.
find_package(OpenEXR CONFIG REQUIRED)
option(LUCENT_WITH_EMBREE "Build the Embree 3 reference backend (--accel embree)" ON)
# MPI (Debian's OpenMPI): `mpirun -n N lucent render ...` (docs/farm.md). Without it Lucent still
# builds, renders parts for any scheduler, and says that mpirun needs it.
option(LUCENT_WITH_MPI "Render over MPI ranks when started by mpirun" ON)
if(LUCENT_WITH_MPI)
    find_package(MPI COMPONENTS CXX)
    if(NOT MPI_CXX_FOUND)
        message(STATUS "MPI not found: building without mpirun support (apt install libopenmpi-dev)")
    endif()
endif()
if(LUCENT_WITH_EMBREE)
    find_package(embree 3 CONFIG REQUIRED)
endif()

add_library(lucent_core STATIC
    src/lucent/core/error.cpp
    src/lucent/core/memory_budget.cpp
    src/lucent/core/parallel.cpp
    src/lucent/core/transform.cpp
    src/lucent/core/sampling.cpp
    src/lucent/core/piecewise.cpp
    src/lucent/bsdf/microfacet.cpp
    src/lucent/bsdf/bsdf.cpp
    src/lucent/geometry/sphere.cpp
    src/lucent/geometry/plane.cpp
    src/lucent/geometry/polygon.cpp
    src/lucent/geometry/cone.cpp
    src/lucent/geometry/disk.cpp
    src/lucent/geometry/shape_set.cpp
    src/lucent/accel/linear_accel.cpp
    src/lucent/accel/bvh_build.cpp
    src/lucent/accel/bvh_accel.cpp
    src/lucent/scene/camera.cpp
    src/lucent/scene/light.cpp
    src/lucent/scene/environment.cpp
    src/lucent/scene/sky.cpp
    src/lucent/scene/material.cpp
    src/lucent/scene/texture.cpp
    src/lucent/scene/surface_maps.cpp
    src/lucent/scene/build_scene.cpp
    src/lucent/scene/scene.cpp
    src/lucent/io/file_io.cpp
    src/lucent/io/nff_reader.cpp
    src/lucent/io/yaml_reader.cpp
    src/lucent/io/image_io.cpp
    src/lucent/io/exr_io.cpp
    src/lucent/io/mesh_reader.cpp
    src/lucent/io/obj_check.cpp
    src/lucent/io/number_words.cpp
    src/lucent/io/assimp_reader.cpp
    src/lucent/io/ply_reader.cpp
    src/lucent/render/film.cpp
    src/lucent/render/checkpoint.cpp
    src/lucent/render/whitted.cpp
    src/lucent/render/estimator.cpp
    src/lucent/render/path.cpp
    src/lucent/render/sppm.cpp
    src/lucent/render/progress.cpp
    src/lucent/render/sampler.cpp
    src/lucent/render/filter.cpp
    src/lucent/render/distribution.cpp
    src/lucent/render/false_color.cpp
    src/lucent/render/ray_tree.cpp
    src/lucent/render/aov.cpp
    src/lucent/render/tonemap.cpp
)
target_include_directories(lucent_core PUBLIC src)
target_compile_definitions(lucent_core PUBLIC LUCENT_VERSION="${PROJECT_VERSION}")
target_link_libraries(lucent_core PUBLIC Threads::Threads fmt::fmt
    PRIVATE yaml-cpp PkgConfig::STB tinyobjloader::tinyobjloader ZLIB::ZLIB assimp::assimp
    OpenEXR::OpenEXR)
if(LUCENT_WITH_EMBREE)
    target_sources(lucent_core PRIVATE src/lucent/accel/embree_accel.cpp)
    target_compile_definitions(lucent_core PUBLIC LUCENT_WITH_EMBREE=1)
    target_link_libraries(lucent_core PRIVATE embree)
endif()

# The subcommands, shared by the program and the benchmarks (compiled once).
add_library(lucent_app STATIC src/lucent/app/commands.cpp src/lucent/app/interrupt.cpp src/lucent/farm/parts.cpp src/lucent/farm/mpi.cpp src/lucent/app/explain.cpp src/lucent/app/report.cpp src/lucent/app/compare.cpp src/lucent/app/tonemap.cpp)
target_link_libraries(lucent_app PUBLIC lucent_core)
if(LUCENT_WITH_MPI AND MPI_CXX_FOUND)
    target_link_libraries(lucent_app PUBLIC MPI::MPI_CXX)
    target_compile_definitions(lucent_app PUBLIC LUCENT_WITH_MPI=1)
endif()

add_executable(lucent src/lucent/app/main.cpp)
target_link_libraries(lucent PRIVATE lucent_app CLI11::CLI11)

add_executable(lucent-bench bench/lucent_bench.cpp)
target_link_libraries(lucent-bench PRIVATE lucent_app CLI11::CLI11)

add_executable(lucent-sampling-bench bench/sampling_bench.cpp)
target_link_libraries(lucent-sampling-bench PRIVATE lucent_app CLI11::CLI11)

if(LUCENT_BUILD_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
    add_executable(lucent_tests
        src/lucent/core/vector_test.cpp
        src/lucent/core/memory_budget_test.cpp
        src/lucent/core/transform_test.cpp
        src/lucent/core/sampling_test.cpp
        src/lucent/core/piecewise_test.cpp
        src/lucent/bsdf/bsdf_test.cpp
        src/lucent/geometry/sphere_test.cpp
        src/lucent/geometry/plane_test.cpp
        src/lucent/geometry/polygon_test.cpp
        src/lucent/geometry/triangle_test.cpp
        src/lucent/geometry/cone_test.cpp
        src/lucent/geometry/disk_test.cpp
        src/lucent/accel/motion_test.cpp
        src/lucent/accel/bvh_accel_test.cpp
        src/lucent/render/whitted_test.cpp
        src/lucent/render/sampler_test.cpp
        src/lucent/render/filter_test.cpp
        src/lucent/render/aov_test.cpp
        src/lucent/render/sppm_test.cpp
        src/lucent/scene/light_test.cpp
        src/lucent/scene/environment_test.cpp
        src/lucent/scene/sky_test.cpp
        src/lucent/scene/camera_test.cpp
        tests/distribution_images_test.cpp
        tests/path_images_test.cpp
        tests/sppm_images_test.cpp
        tests/explain_test.cpp
        src/lucent/app/report_test.cpp
        src/lucent/io/nff_reader_test.cpp
        src/lucent/io/yaml_reader_test.cpp
        src/lucent/io/image_io_test.cpp
        src/lucent/geometry/index_table_test.cpp
        src/lucent/io/exr_io_test.cpp
        src/lucent/io/assimp_reader_test.cpp
        src/lucent/io/ply_reader_test.cpp
        src/lucent/io/obj_check_test.cpp
        src/lucent/io/file_io_test.cpp
        src/lucent/scene/texture_test.cpp
        src/lucent/scene/surface_maps_test.cpp
        src/lucent/scene/file_material_test.cpp
        tests/analytic_images_test.cpp
        tests/spd_statistics_test.cpp
        tests/gallery_test.cpp
        tests/cli_test.cpp
        tests/fuzz_corpus_test.cpp
        tests/aov_cli_test.cpp
        tests/path_cli_test.cpp
        tests/sppm_cli_test.cpp
        src/lucent/app/compare_test.cpp
        tests/compare_cli_test.cpp
        src/lucent/render/tonemap_test.cpp
        tests/tonemap_cli_test.cpp
        tests/photography_images_test.cpp
        tests/photography_cli_test.cpp
        tests/resume_cli_test.cpp
        tests/farm_cli_test.cpp
        tests/mpi_cli_test.cpp
    )
    target_include_directories(lucent_tests PRIVATE tests)
    target_link_libraries(lucent_tests PRIVATE lucent_core lucent_app OpenEXR::OpenEXR GTest::gtest_main)
    target_compile_definitions(lucent_tests PRIVATE
        LUCENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        LUCENT_BINARY="$<TARGET_FILE:lucent>")
    add_dependencies(lucent_tests lucent)
    if(LUCENT_WITH_EMBREE)
        target_sources(lucent_tests PRIVATE src/lucent/accel/embree_accel_test.cpp)
    endif()
    include(GoogleTest)
    gtest_discover_tests(lucent_tests DISCOVERY_TIMEOUT 60)
endif()

if(LUCENT_FUZZ)
    foreach(reader nff yaml obj ply)
        add_executable(${reader}_fuzz fuzz/${reader}_fuzz.cpp)
        target_link_libraries(${reader}_fuzz PRIVATE lucent_core)
        target_link_options(${reader}_fuzz PRIVATE -fsanitize=fuzzer)
    endforeach()
endif()
