cmake_minimum_required(VERSION 3.25)
project(HyCAR VERSION 0.1.0 DESCRIPTION "Hybrid Control for Autonomous Robots" LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
add_compile_options(-Wall -Wextra)

# Fuzzing: -DHYCAR_FUZZ=ON adds libFuzzer's coverage instrumentation to a sanitizer build
# (address,undefined unless HYCAR_SANITIZE says otherwise) and one fuzz target per file reader in
# tests/fuzz/ (tools/fuzz.sh runs them). CI builds the unit tests and the fuzz targets in one such
# tree (tools/ci-sanitizers.sh): a second ASan tree only for the fuzzers would cost CI seven
# minutes, the coverage counters cost the unit tests a few seconds. MRPT, assimp and CGAL stay
# uninstrumented: the fuzzer's coverage is HyCAR's, and their bugs show where our code hands them
# bytes.
set(HYCAR_SANITIZE "" CACHE STRING "sanitizers to build with (thread, or address,undefined)")
option(HYCAR_FUZZ "libFuzzer targets for the file readers (clang only)" OFF)
if(HYCAR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HYCAR_FUZZ needs clang, for libFuzzer; this is ${CMAKE_CXX_COMPILER_ID} "
                        "(configure a fresh build directory with CC=clang CXX=clang++)")
  endif()
  if(NOT HYCAR_SANITIZE)
    set(HYCAR_SANITIZE address,undefined CACHE STRING "" FORCE)
  elseif(NOT HYCAR_SANITIZE MATCHES "address")
    message(FATAL_ERROR "HYCAR_FUZZ needs AddressSanitizer; HYCAR_SANITIZE is ${HYCAR_SANITIZE}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Sanitizer builds: -DHYCAR_SANITIZE=thread runs the multithreaded tests under ThreadSanitizer,
# -DHYCAR_SANITIZE=address,undefined the rest. MRPT and OpenCV stay uninstrumented. At -O1 and
# with line tables only, which is all a report's stack needs: full debug information and -O3
# doubled the compile time of the CGAL files, and CI builds two such trees (tools/ci-sanitizers.sh,
# where clang compiles them in half the time gcc takes).
if(HYCAR_SANITIZE)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(hycar_line_tables -gline-tables-only)
  else()
    set(hycar_line_tables -g1)
  endif()
  add_compile_options(-fsanitize=${HYCAR_SANITIZE} -fno-omit-frame-pointer -O1 ${hycar_line_tables})
  add_link_options(-fsanitize=${HYCAR_SANITIZE})
  if(HYCAR_SANITIZE MATCHES "undefined")
    # Without UBSan's vptr check: CGAL's arrangement handles cast list nodes to the derived face
    # and halfedge types, which it reports on every drawing, in CGAL and in our calls through them.
    add_compile_options(-fno-sanitize=vptr)
    add_link_options(-fno-sanitize=vptr)
  endif()
  if(HYCAR_SANITIZE MATCHES "address")
    # Every executable and plug-in gets allocation functions that throw std::bad_alloc as the
    # standard says (tests/sanitize/throwing_new.cpp): the memory cap's refusals depend on it.
    add_library(hycar_throwing_new OBJECT tests/sanitize/throwing_new.cpp)
    link_libraries(hycar_throwing_new)
  endif()
endif()

# Before CGAL, whose CMake files declare BUILD_TESTING with a default of OFF.
include(CTest)

find_package(PkgConfig REQUIRED)
pkg_check_modules(DXFLIB REQUIRED IMPORTED_TARGET dxflib)
find_package(mrpt-maps REQUIRED)
find_package(mrpt-config REQUIRED)
find_package(mrpt-io REQUIRED)
find_package(mrpt-slam REQUIRED)
find_package(mrpt-nav REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
# FreeType, for the topology picture's labels, which are UTF-8 ("Fællesrum"), where the Hershey
# fonts have ASCII only. Not a component above: OpenCV_LIBS is linked into every target, and
# only libhycar draws labels.
if(NOT TARGET opencv_freetype)
  message(FATAL_ERROR "OpenCV's freetype module is missing: install libopencv-contrib-dev "
                      "(tools/install-deps.sh)")
endif()
# CGAL's own build-type check warns about Release on every configure; we set the type ourselves.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL REQUIRED)
# Header-only parts: the ziggurat normal distribution of Boost.Random.
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Catch2 2 REQUIRED)

# Where the built-in defaults (maps/, config/) are found when the binary runs from the build tree.
set(HYCAR_DATA_DIR ${CMAKE_SOURCE_DIR})

add_subdirectory(libhycar)
add_subdirectory(simulator)
add_subdirectory(simulator/scene)
add_subdirectory(simulator/window)
add_subdirectory(simulator/view)
add_subdirectory(app)
add_subdirectory(tools)

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(HYCAR_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
