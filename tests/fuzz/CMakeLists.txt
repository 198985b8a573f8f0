# One libFuzzer executable per file reader (-DHYCAR_FUZZ=ON; tools/fuzz.sh runs them), and the
# tool that writes the seed files tests/data lacks: small MRPT rawlogs, grids and simple maps.
# The allocation functions are the ASan build's (../sanitize/throwing_new.cpp), with the live
# heap held to 256 MiB (fuzz_heap_cap.cpp).
foreach(target dxf ini model rawlog grid)
  add_executable(fuzz_${target} fuzz_${target}.cpp fuzz_heap_cap.cpp)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_dxf PRIVATE hycar)
target_link_libraries(fuzz_ini PRIVATE hycar_experiment)
target_link_libraries(fuzz_model PRIVATE simrob3d)
target_link_libraries(fuzz_rawlog PRIVATE hycar)
target_link_libraries(fuzz_grid PRIVATE hycar)

add_executable(fuzz_seeds make_seeds.cpp)
target_link_libraries(fuzz_seeds PRIVATE hycar)
target_include_directories(fuzz_seeds PRIVATE ${CMAKE_SOURCE_DIR}/tests/unit)
