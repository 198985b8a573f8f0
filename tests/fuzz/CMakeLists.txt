# One libFuzzer executable per file reader (-DHYCAR_FUZZ=ON; tools/fuzz.sh runs them), and the
# tool that writes the seed files tests/data lacks: small MRPT rawlogs, grids and simple maps.
# The allocation functions throw std::bad_alloc where the capped readers would see it, with the
# live heap held to 256 MiB (see ../sanitize/throwing_new.cpp).
add_library(fuzz_throwing_new OBJECT ../sanitize/throwing_new.cpp)
target_compile_definitions(fuzz_throwing_new PRIVATE HYCAR_NEW_HEAP_CAP_MIB=256)
foreach(target dxf ini model rawlog grid)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE fuzz_throwing_new)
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
