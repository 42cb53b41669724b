# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(lucent VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Every library Lucent links is in the system's search path (libmpi.so.40 too, though CMake finds
# it through openmpi/lib), so the build tree needs no run path. CMake's padded one ended with an
# empty entry, which made the loader look for each library in the current directory first.
set(CMAKE_SKIP_BUILD_RPATH ON)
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
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# xxHash, header-only (XXH_INLINE_ALL): the image hash, with no library to load at start-up.
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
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
    src/lucent/core/hash.cpp
    src/lucent/core/shared_library.cpp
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
    src/lucent/accel/bvh_spatial.cpp
    src/lucent/accel/bvh_accel.cpp
    src/lucent/scene/camera.cpp
    src/lucent/scene/light.cpp
    src/lucent/scene/environment.cpp
    src/lucent/scene/sky.cpp
    src/lucent/scene/animation.cpp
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
target_link_libraries(lucent_core PUBLIC Threads::Threads fmt::fmt ${CMAKE_DL_LIBS}
    PRIVATE yaml-cpp PkgConfig::STB tinyobjloader::tinyobjloader ZLIB::ZLIB)
# OpenEXR's headers only: io/exr_io.cpp opens its C library (OpenEXRCore) by its soname when an
# EXR is first read or written, and the C++ library for the DWA files that 3.1's Core cannot read.
target_include_directories(lucent_core SYSTEM PRIVATE
                           $<TARGET_PROPERTY:OpenEXR::OpenEXRCore,INTERFACE_INCLUDE_DIRECTORIES>
                           $<TARGET_PROPERTY:OpenEXR::OpenEXR,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(lucent_core PRIVATE
    LUCENT_OPENEXR_CORE_SONAME="$<TARGET_SONAME_FILE_NAME:OpenEXR::OpenEXRCore>"
    LUCENT_OPENEXR_SONAME="$<TARGET_SONAME_FILE_NAME:OpenEXR::OpenEXR>")
# assimp's headers only: io/assimp_reader.cpp opens libassimp by its soname when first used.
target_include_directories(lucent_core PRIVATE
                           $<TARGET_PROPERTY:assimp::assimp,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(lucent_core PRIVATE
                           LUCENT_ASSIMP_SONAME="$<TARGET_SONAME_FILE_NAME:assimp::assimp>")
# Only xxhash.h's include path: core/hash.cpp compiles XXH3 in (XXH_INLINE_ALL), nothing is linked.
target_include_directories(lucent_core PRIVATE ${XXHASH_INCLUDE_DIRS})
if(LUCENT_WITH_EMBREE)
    target_sources(lucent_core PRIVATE src/lucent/accel/embree_accel.cpp)
    target_compile_definitions(lucent_core PUBLIC LUCENT_WITH_EMBREE=1)
    # Embree's headers only: embree_accel.cpp opens libembree3 by its soname when first used.
    target_include_directories(lucent_core PRIVATE
                               $<TARGET_PROPERTY:embree,INTERFACE_INCLUDE_DIRECTORIES>)
    target_compile_definitions(lucent_core PRIVATE
                               LUCENT_EMBREE_SONAME="$<TARGET_SONAME_FILE_NAME:embree>")
    if(LUCENT_SANITIZE)
        # GCC 12's LeakSanitizer can crash at exit ("Tracer caught signal 11") reading the
        # dynamic TLS of the threads that a dlopened Embree's oneTBB leaves running (once in a
        # run of the tests). The sanitized build loads Embree at start, so its TLS is static;
        # the dlopen then finds it loaded.
        target_link_libraries(lucent_core PUBLIC embree)
    endif()
endif()

# The subcommands, shared by the program and the benchmarks (compiled once).
add_library(lucent_app STATIC src/lucent/app/commands.cpp src/lucent/app/frames.cpp src/lucent/app/interrupt.cpp src/lucent/farm/parts.cpp src/lucent/farm/mpi.cpp src/lucent/app/explain.cpp src/lucent/app/report.cpp src/lucent/app/compare.cpp src/lucent/app/tonemap.cpp src/lucent/app/session.cpp
    src/lucent/app/json.cpp)
# nlohmann-json is header-only, and explain.h hands its documents out: PUBLIC.
target_link_libraries(lucent_app PUBLIC lucent_core nlohmann_json::nlohmann_json)
if(LUCENT_WITH_MPI AND MPI_CXX_FOUND)
    # MPI's headers only: farm/mpi.cpp opens libmpi by its soname under mpirun, so other runs
    # do not load it. The soname is the file's name up to its major version (libmpi.so.40 for
    # libmpi.so.40.30.4; CMake 3.25's READ_ELF gives no SONAME). Lucent calls MPI's C interface.
    set(LUCENT_MPI_SONAME "")
    foreach(library IN LISTS MPI_CXX_LIBRARIES)
        if(library MATCHES "/lib(mpi|mpich)\\.so$")
            file(REAL_PATH "${library}" real)
            get_filename_component(real "${real}" NAME)
            if(real MATCHES "^(lib[a-z]+\\.so\\.[0-9]+)")
                set(LUCENT_MPI_SONAME "${CMAKE_MATCH_1}")
            endif()
        endif()
    endforeach()
    if(NOT LUCENT_MPI_SONAME)
        message(FATAL_ERROR "no libmpi among MPI's libraries (${MPI_CXX_LIBRARIES})")
    endif()
    target_include_directories(lucent_app PRIVATE
                               $<TARGET_PROPERTY:MPI::MPI_CXX,INTERFACE_INCLUDE_DIRECTORIES>)
    target_compile_definitions(lucent_app PUBLIC LUCENT_WITH_MPI=1
        PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1 LUCENT_MPI_SONAME="${LUCENT_MPI_SONAME}"
                LUCENT_MPI_PACKAGE="libopenmpi3")
endif()

# The Python module `lucent` (docs/python.md), into build/python: optional, built where Debian's
# pybind11-dev, python3-dev and python3-numpy are installed (scripts/install-deps.sh installs them).
option(LUCENT_WITH_PYTHON "Build the lucent Python module (pybind11) into build/python" ON)
if(LUCENT_WITH_PYTHON)
    # Debian's pybind11 and NumPy belong to /usr/bin/python3: prefer it to a pyenv or conda
    # python3 earlier on PATH, which lacks them (-DPython_EXECUTABLE=... chooses another).
    if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
        set(Python_EXECUTABLE /usr/bin/python3)
    endif()
    find_package(Python 3 COMPONENTS Interpreter Development.Module NumPy)
    if(Python_FOUND AND Python_NumPy_FOUND)
        set(PYBIND11_FINDPYTHON ON)
        find_package(pybind11 CONFIG)
    endif()
    if(NOT pybind11_FOUND)
        message(STATUS "pybind11, python3-dev or python3-numpy not found: building without the "
                       "Python module (apt install pybind11-dev python3-dev python3-numpy)")
    endif()
endif()
if(pybind11_FOUND)
    pybind11_add_module(lucent_python MODULE NO_EXTRAS src/lucent/app/python/lucent_module.cpp)
    set_target_properties(lucent_python PROPERTIES OUTPUT_NAME lucent
                          LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
    target_link_libraries(lucent_python PRIVATE lucent_app)
endif()

# `lucent serve` (docs/viewer.md), with Debian's cpp-httplib; without it the command says so.
# The page is embedded in the program: no file is served from disk.
option(LUCENT_WITH_SERVE "Build the viewer, lucent serve (cpp-httplib)" ON)
if(LUCENT_WITH_SERVE)
    pkg_check_modules(HTTPLIB IMPORTED_TARGET cpp-httplib)
endif()
if(HTTPLIB_FOUND)
    # A module that `lucent serve` loads (serve_module.cpp), with its own copy of the static
    # libraries: cpp-httplib and OpenSSL then cost the other commands no start-up time
    # (docs/performance.md).
    file(READ src/lucent/app/serve/page.html LUCENT_PAGE)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS src/lucent/app/serve/page.html)
    configure_file(src/lucent/app/serve/page.inc.in
                   ${CMAKE_BINARY_DIR}/generated/lucent/app/serve/page.inc @ONLY)
    add_library(lucent_serve MODULE src/lucent/app/serve/serve.cpp)
    set_target_properties(lucent_serve PROPERTIES PREFIX "" OUTPUT_NAME lucent-serve
                          LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/lucent)
    target_include_directories(lucent_serve PRIVATE ${CMAKE_BINARY_DIR}/generated)
    target_compile_definitions(lucent_serve PRIVATE LUCENT_WITH_SERVE=1)
    target_link_libraries(lucent_serve PRIVATE lucent_app PkgConfig::HTTPLIB)
elseif(LUCENT_WITH_SERVE)
    message(STATUS "cpp-httplib not found: building without lucent serve (apt install libcpp-httplib-dev)")
endif()

# The shared modules (Python, the viewer) link the static libraries: they are compiled
# position-independent, without semantic interposition so that GCC still inlines calls within a
# file.
if(pybind11_FOUND OR HTTPLIB_FOUND)
    set_target_properties(lucent_core lucent_app PROPERTIES POSITION_INDEPENDENT_CODE ON)
    target_compile_options(lucent_core PUBLIC -fno-semantic-interposition)
endif()

add_executable(lucent src/lucent/app/main.cpp src/lucent/app/serve/serve_module.cpp)
target_link_libraries(lucent PRIVATE lucent_app CLI11::CLI11 ${CMAKE_DL_LIBS})
if(TARGET lucent_serve)
    target_compile_definitions(lucent PRIVATE LUCENT_SERVE_MODULE=1)
    add_dependencies(lucent lucent_serve)  # `ninja lucent` builds what `lucent serve` loads
endif()
# Only the shared libraries the program calls are loaded: each costs start-up time (relocation),
# and OpenMPI's C++ bindings, which Lucent does not use, are one.
if(NOT LUCENT_SANITIZE)  # the sanitized build keeps Embree loaded at start (above)
    target_link_options(lucent PRIVATE -Wl,--as-needed)
endif()

add_executable(lucent-bench bench/lucent_bench.cpp)
target_link_libraries(lucent-bench PRIVATE lucent_app CLI11::CLI11)

add_executable(lucent-sampling-bench bench/sampling_bench.cpp)
target_link_libraries(lucent-sampling-bench PRIVATE lucent_app CLI11::CLI11)

add_executable(lucent-obj-bench bench/obj_bench.cpp)
target_link_libraries(lucent-obj-bench PRIVATE lucent_app CLI11::CLI11)

add_executable(lucent-polygon-bench bench/polygon_bench.cpp)
target_link_libraries(lucent-polygon-bench PRIVATE lucent_app CLI11::CLI11)

if(LUCENT_BUILD_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
    add_executable(lucent_tests
        src/lucent/core/vector_test.cpp
        src/lucent/core/parallel_test.cpp
        src/lucent/core/memory_budget_test.cpp
        src/lucent/core/transform_test.cpp
        src/lucent/core/hash_test.cpp
        src/lucent/core/shared_library_test.cpp
        src/lucent/core/sampling_test.cpp
        src/lucent/core/piecewise_test.cpp
        src/lucent/core/zeroed_allocator_test.cpp
        src/lucent/bsdf/bsdf_test.cpp
        src/lucent/geometry/sphere_test.cpp
        src/lucent/geometry/plane_test.cpp
        src/lucent/geometry/polygon_test.cpp
        src/lucent/geometry/triangle_test.cpp
        src/lucent/geometry/cone_test.cpp
        src/lucent/geometry/disk_test.cpp
        src/lucent/accel/motion_test.cpp
        src/lucent/accel/bvh_accel_test.cpp
        src/lucent/accel/bvh_build_test.cpp
        src/lucent/accel/bvh_traverse_test.cpp
        src/lucent/accel/bvh_spatial_test.cpp
        src/lucent/accel/sphere_packet_test.cpp
        src/lucent/accel/cone4_test.cpp
        src/lucent/accel/triangle_packet_test.cpp
        src/lucent/accel/disk4_test.cpp
        src/lucent/accel/polygon4_test.cpp
        src/lucent/render/whitted_test.cpp
        src/lucent/render/sampler_test.cpp
        src/lucent/render/filter_test.cpp
        src/lucent/render/aov_test.cpp
        src/lucent/render/film_test.cpp
        src/lucent/render/sppm_test.cpp
        src/lucent/scene/light_test.cpp
        src/lucent/scene/environment_test.cpp
        src/lucent/scene/sky_test.cpp
        src/lucent/scene/camera_test.cpp
        src/lucent/scene/animation_test.cpp
        tests/distribution_images_test.cpp
        tests/path_images_test.cpp
        tests/sppm_images_test.cpp
        tests/explain_test.cpp
        src/lucent/app/report_test.cpp
        src/lucent/app/frame_all_test.cpp
        src/lucent/io/nff_reader_test.cpp
        src/lucent/io/yaml_reader_test.cpp
        src/lucent/io/image_io_test.cpp
        src/lucent/geometry/index_table_test.cpp
        src/lucent/io/exr_io_test.cpp
        src/lucent/io/assimp_reader_test.cpp
        src/lucent/io/ply_reader_test.cpp
        src/lucent/io/obj_check_test.cpp
        src/lucent/io/mesh_reader_test.cpp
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
        src/lucent/app/json_test.cpp
        tests/compare_cli_test.cpp
        src/lucent/render/tonemap_test.cpp
        tests/tonemap_cli_test.cpp
        tests/photography_images_test.cpp
        tests/photography_cli_test.cpp
        tests/resume_cli_test.cpp
        tests/farm_cli_test.cpp
        tests/mpi_cli_test.cpp
        tests/animation_cli_test.cpp
        tests/first_steps_cli_test.cpp
        tests/tutorial_images_test.cpp
    )
    target_include_directories(lucent_tests PRIVATE tests)
    target_link_libraries(lucent_tests PRIVATE lucent_core lucent_app OpenEXR::OpenEXR ZLIB::ZLIB GTest::gtest_main)
    target_compile_definitions(lucent_tests PRIVATE
        LUCENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        LUCENT_BINARY="$<TARGET_FILE:lucent>")
    add_dependencies(lucent_tests lucent)
    if(LUCENT_SANITIZE)
        # The sanitized program links Embree, and with it oneTBB (see lucent_core above).
        target_compile_definitions(lucent_tests PRIVATE LUCENT_SANITIZED_BUILD=1)
    endif()
    if(LUCENT_WITH_EMBREE)
        target_sources(lucent_tests PRIVATE src/lucent/accel/embree_accel_test.cpp)
    endif()
    include(GoogleTest)
    gtest_discover_tests(lucent_tests DISCOVERY_TIMEOUT 60)
    if(pybind11_FOUND)
        # The Python module's tests (tests/python), with Debian's python3-pytest.
        add_test(NAME python_module COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                 ${PROJECT_SOURCE_DIR}/tests/python/test_module.py)
        set(python_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python;LUCENT_BINARY=$<TARGET_FILE:lucent>")
        if(LUCENT_SANITIZE)
            # An instrumented module in an uninstrumented python3: AddressSanitizer's runtime
            # must be loaded first, with libstdc++ beside it (else its __cxa_throw interceptor
            # finds nothing to call and aborts at the first C++ exception), and the
            # interpreter's own allocations are not ours to report.
            execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                            OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
            execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
                            OUTPUT_VARIABLE cxx_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
            list(APPEND python_env "LD_PRELOAD=${asan_runtime} ${cxx_runtime}"
                 "ASAN_OPTIONS=detect_leaks=0")
        endif()
        set_tests_properties(python_module PROPERTIES ENVIRONMENT "${python_env}")
    endif()
    if(Python_Interpreter_FOUND)
        # The scene writers of bench/scenes.sh, against the SPD files that ship.
        add_test(NAME bench_scripts COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                 ${PROJECT_SOURCE_DIR}/tests/python/test_bench_scripts.py)
    endif()
    if(Python_Interpreter_FOUND AND HTTPLIB_FOUND)
        # `lucent serve` in headless chromium (skipped, saying so, where chromium is absent);
        # its screenshots go to build/viewer-screenshots (docs/viewer.md shows them).
        add_test(NAME viewer_browser COMMAND ${Python_EXECUTABLE} -m pytest -q -rs
                 -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python/test_viewer.py)
        set_tests_properties(viewer_browser PROPERTIES TIMEOUT 60 ENVIRONMENT
            "LUCENT_BINARY=$<TARGET_FILE:lucent>;LUCENT_SCREENSHOTS=${CMAKE_BINARY_DIR}/viewer-screenshots")
    endif()
endif()

if(LUCENT_FUZZ)
    foreach(reader nff yaml obj ply exr)
        add_executable(${reader}_fuzz fuzz/${reader}_fuzz.cpp)
        target_link_libraries(${reader}_fuzz PRIVATE lucent_core)
        target_link_options(${reader}_fuzz PRIVATE -fsanitize=fuzzer)
    endforeach()
endif()

# `lucent --version` names the commit, read when CMake configures (only main.cpp sees it, so a
# new commit rebuilds one file); "unknown" outside a git checkout, as in a source tarball.
find_package(Git QUIET)
set(LUCENT_GIT_COMMIT "unknown")
if(GIT_FOUND)
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE commit
        OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_status)
    if(git_status EQUAL 0 AND commit)
        set(LUCENT_GIT_COMMIT "${commit}")
    endif()
endif()
set_property(SOURCE src/lucent/app/main.cpp APPEND PROPERTY COMPILE_DEFINITIONS
    LUCENT_GIT_COMMIT="${LUCENT_GIT_COMMIT}")

# `make install` (PREFIX, DESTDIR) and `make package` (a .deb): Debian's layout under the prefix.
include(GNUInstallDirs)
install(TARGETS lucent RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET lucent_serve)
    # Found from the program as ../lib/lucent/ (serve_module.cpp).
    install(TARGETS lucent_serve LIBRARY DESTINATION lib/lucent)
endif()
install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/lucent/scenes)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES man/lucent.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES scripts/completion/lucent.bash
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME lucent)
if(TARGET lucent_python)
    # The Python module, where Debian's python3 looks for packages outside its own.
    set(LUCENT_PYTHON_DIR "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages" CACHE STRING
        "Where make install puts the Python module, under the prefix")
    install(TARGETS lucent_python LIBRARY DESTINATION ${LUCENT_PYTHON_DIR})
endif()
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME lucent)
set(CPACK_PACKAGE_VENDOR "Lucent")
set(CPACK_PACKAGE_CONTACT "Lucent developers <lucent@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Whitted, distribution and path tracing ray tracer")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
# Depends: the Debian packages of the shared libraries lucent links, found by dpkg-shlibdeps.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Opened only when used (core/shared_library.h), so dpkg-shlibdeps does not see them: assimp
# reads PLY, STL and glTF meshes, and OpenEXR (its C and C++ libraries, one package) EXR images;
# Embree is the optional reference backend, and OpenMPI runs renders under mpirun.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libassimp5, libopenexr-3-1-30")
set(recommends "")
if(LUCENT_WITH_EMBREE)
    list(APPEND recommends libembree3-3)
endif()
if(LUCENT_WITH_MPI AND MPI_CXX_FOUND)
    list(APPEND recommends libopenmpi3)
endif()
list(JOIN recommends ", " CPACK_DEBIAN_PACKAGE_RECOMMENDS)
include(CPack)

if(LUCENT_BUILD_TESTS)
    # Installs into a temporary root and renders the demo scene from there (tests/install_test.sh).
    add_test(NAME Install.RendersTheDemoFromATemporaryRoot
             COMMAND ${PROJECT_SOURCE_DIR}/tests/install_test.sh ${PROJECT_BINARY_DIR})
endif()
