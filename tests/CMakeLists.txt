# Unit tests mirror the library's modules under unit/<module>/; every file there joins one
# Catch2 executable whose test cases ctest lists one by one. Benchmarks live in bench/ and build
# into hycar_bench, which the default ctest run does not execute.
file(GLOB_RECURSE unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(hycar_tests ${unit_sources})
find_package(Threads REQUIRED)
find_package(OpenGL REQUIRED)  # the live window's test reads the window's pixels back
target_link_libraries(hycar_tests PRIVATE OpenGL::GL hycar hycar_experiment simrob3d simrob3d_scene simrob3d_window Catch2::Catch2 PkgConfig::DXFLIB ${OpenCV_LIBS} Threads::Threads)
target_include_directories(hycar_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit)
target_compile_definitions(hycar_tests PRIVATE
  HYCAR_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  HYCAR_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  HYCAR_TOOLS_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  HYCAR_PLUGIN_DIR="${CMAKE_LIBRARY_OUTPUT_DIRECTORY}")

# Unity builds: the test executables compile their files in batches, one translation unit a batch
# (CMake's UNITY_BUILD), since nearly all of a test file's 4 s is parsing the same MRPT, Eigen,
# Boost and Catch2 headers, and CI compiles hycar_tests twice (the Release and the ASan trees) and
# hycar_thread_tests once more (TSan), on 2 cores. Measured on 2 cores, hycar_tests from scratch:
# GCC Release 467 s of CPU for the 103 files, 172-219 s in batches of 12 (8: 218-236 s, 16: 198 s);
# clang 322 s, 147 s in batches of 12 (8: 176 s). The price: the files of a batch share one scope,
# so test files must not define clashing names at file scope, in an anonymous namespace or not:
# the build's directories and shared helpers live in unit/support/ (paths.h, ...), a file's own
# helpers get names that say what they are, and a `using namespace` at file scope reaches the
# files after it in its batch. A file that must stand alone (Catch's main; GL headers in
# nanogui's order) is kept out with SKIP_UNITY_BUILD_INCLUSION. -DHYCAR_UNITY_TESTS=OFF compiles
# each file alone, for editing one test over and over; HYCAR_UNITY_BATCH_SIZE=0 puts all in one.
option(HYCAR_UNITY_TESTS "compile the test executables as unity builds" ON)
set(HYCAR_UNITY_BATCH_SIZE 12 CACHE STRING "test files in one translation unit of a unity build")
set_source_files_properties(unit/main.cpp bench/main.cpp unit/window/live_window_test.cpp
                            bench/view_bench.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
function(hycar_unity_build target)
  set_target_properties(${target} PROPERTIES UNITY_BUILD ${HYCAR_UNITY_TESTS}
                        UNITY_BUILD_BATCH_SIZE ${HYCAR_UNITY_BATCH_SIZE})
endfunction()
hycar_unity_build(hycar_tests)

include(Catch)
catch_discover_tests(hycar_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# The live window's cases ([.window], hidden from the list above) on a virtual display.
find_program(XVFB_RUN xvfb-run REQUIRED)
add_test(NAME "live window, under xvfb-run"
         COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:hycar_tests> "[window]")
set_tests_properties("live window, under xvfb-run" PROPERTIES
                     WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} LABELS window)

# The multithreaded tests alone (the blackboard, the controller's schedulers and modules, and the
# expected-range tables filled from several threads),
# for a ThreadSanitizer tree (tools/ci-sanitizers.sh), which then need not compile and link the
# other hundred test files and the command-line tools. Not a ctest entry: hycar_tests holds them.
file(GLOB thread_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/blackboard/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/unit/controller/*.cpp
     # Threads that fill one table's samples at once.
     ${CMAKE_CURRENT_SOURCE_DIR}/unit/localizer/expected_range_table_test.cpp)
add_executable(hycar_thread_tests EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/unit/main.cpp
               ${thread_sources})
target_link_libraries(hycar_thread_tests PRIVATE hycar hycar_experiment simrob3d Catch2::Catch2
                      ${OpenCV_LIBS} Threads::Threads)
target_include_directories(hycar_thread_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit)
target_compile_definitions(hycar_thread_tests PRIVATE
  HYCAR_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  HYCAR_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  HYCAR_PLUGIN_DIR="${CMAKE_LIBRARY_OUTPUT_DIRECTORY}")
add_dependencies(hycar_thread_tests hycar_controller)
hycar_unity_build(hycar_thread_tests)

file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
add_executable(hycar_bench ${bench_sources})
target_link_libraries(hycar_bench PRIVATE hycar hycar_experiment simrob3d simrob3d_window Catch2::Catch2)
target_compile_definitions(hycar_bench PRIVATE
  CATCH_CONFIG_ENABLE_BENCHMARKING HYCAR_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  HYCAR_PLUGIN_DIR="${CMAKE_LIBRARY_OUTPUT_DIRECTORY}")
add_dependencies(hycar_bench ${SIMROB3D_CONTROLLERS} hycar_controller simrob3d_view)
hycar_unity_build(hycar_bench)

# The command-line tests run the real executables.
add_dependencies(hycar_tests hycar_app hycar-dxf2grid hycar-dxf2topo hycar-dxf2model ${SIMROB3D_CONTROLLERS} hycar_controller simrob3d_view)

# The real floor plans beside the project (../shared/floorplans: nine DXF plans with their ground
# truth), scored by hycar score-plans: the test passes when at least HYCAR_FLOORPLANS_MIN_PASS of
# them pass, a figure to raise as the conversion learns more of them. A clone without the corpus
# reports the test skipped (--skip-missing exits 77), not passed.
set(HYCAR_FLOORPLANS_DIR "${CMAKE_SOURCE_DIR}/../shared/floorplans" CACHE PATH
    "floor-plan corpus (manifest.json and plans/) the floorplans test scores")
set(HYCAR_FLOORPLANS_MIN_PASS 8 CACHE STRING
    "how many plans of the corpus must pass for the floorplans test to pass")
add_test(NAME floorplans
         COMMAND hycar_app score-plans ${HYCAR_FLOORPLANS_DIR}/manifest.json
                 ${HYCAR_FLOORPLANS_DIR}/plans --min-pass ${HYCAR_FLOORPLANS_MIN_PASS}
                 --skip-missing)
set_tests_properties(floorplans PROPERTIES SKIP_RETURN_CODE 77 LABELS corpus)

# The shipped fault scenarios, each a test of its [expect] in a short form: three seeds instead
# of the ten their comments run, afresh (fault_batch.cmake). hycar batch exits 1 when the runs do
# not meet [expect].
file(GLOB fault_scenarios CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/config/faults/*.ini)
foreach(scenario ${fault_scenarios})
  get_filename_component(name ${scenario} NAME_WE)
  add_test(NAME fault-${name}
           COMMAND ${CMAKE_COMMAND} -DHYCAR=$<TARGET_FILE:hycar_app> -DSCENARIO=${scenario}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/fault-runs/${name}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/fault_batch.cmake)
  set_tests_properties(fault-${name} PROPERTIES LABELS faults)
endforeach()

# The 3-D arena's scenarios (config/3d/), likewise each a test of its [expect] over three seeds.
foreach(name arena-tour arena-localize)
  add_test(NAME 3d-${name}
           COMMAND ${CMAKE_COMMAND} -DHYCAR=$<TARGET_FILE:hycar_app>
                   -DSCENARIO=${CMAKE_SOURCE_DIR}/config/3d/${name}.ini
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/3d-runs/${name}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/fault_batch.cmake)
  set_tests_properties(3d-${name} PROPERTIES LABELS 3d)
endforeach()

# The navigation matrix (config/navigation/matrix): robots other than the paper's on real plans
# of ../shared/floorplans at derived defaults, one seed per cell against its [expect]. Skipped
# (77) when the corpus is not beside the clone.
add_test(NAME navigation-matrix
         COMMAND bash ${CMAKE_SOURCE_DIR}/tools/navigation-matrix.sh 1 2
                 ${CMAKE_CURRENT_BINARY_DIR}/matrix-runs)
set_tests_properties(navigation-matrix PROPERTIES SKIP_RETURN_CODE 77 LABELS navigation
                     ENVIRONMENT HYCAR=$<TARGET_FILE:hycar_app>)

# The doc-test: every command of README.md and docs/*.md, run against this build in scratch
# copies of the inputs (tools/doc-test.sh says how commands are marked), and README.md at most
# 250 lines.
add_test(NAME docs
         COMMAND bash ${CMAKE_SOURCE_DIR}/tools/doc-test.sh ${CMAKE_BINARY_DIR}
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(docs PROPERTIES LABELS docs TIMEOUT 600)
