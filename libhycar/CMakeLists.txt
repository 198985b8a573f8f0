# One library, one folder per module; sources are picked up per module so adding a file to a
# module needs no edit here.
set(HYCAR_MODULES core config maps localizer deliberative vital functional blackboard controller)

set(HYCAR_SOURCES)
foreach(module IN LISTS HYCAR_MODULES)
  file(GLOB module_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${module}/*.cpp)
  list(APPEND HYCAR_SOURCES ${module_sources})
endforeach()

add_library(hycar ${HYCAR_SOURCES})
add_library(hycar::hycar ALIAS hycar)
target_include_directories(hycar PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>)
target_link_libraries(hycar
  PUBLIC mrpt::maps mrpt::slam mrpt::nav mrpt::config mrpt::io nlohmann_json::nlohmann_json Boost::headers
  PRIVATE PkgConfig::DXFLIB CGAL::CGAL ${OpenCV_LIBS} opencv_freetype)
target_include_directories(hycar SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

configure_file(include/hycar/core/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/hycar/core/version.h @ONLY)

# The experiments sit above both the library and the simulator: they run scenarios in SimRob3D
# with HyCAR's modules riding along, and score and report them. SimRob3D itself knows neither.
# The controller ABI's adapter: converts SR3_* structs to HyCAR's types. It reads only the C ABI
# header of SimRob3D, the contract both sides share, so the plug-in needs nothing of the simulator.
file(GLOB abi_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/abi/*.cpp)
add_library(hycar_abi ${abi_sources})
target_include_directories(hycar_abi PUBLIC ${CMAKE_SOURCE_DIR}/simulator/include)
target_link_libraries(hycar_abi PUBLIC hycar)

# The HyCAR controller as SimRob3D loads it: libhycar_controller.so behind controller_api.h.
add_library(hycar_controller MODULE plugin/hycar_controller_plugin.cpp)
target_link_libraries(hycar_controller PRIVATE hycar_abi)
set_target_properties(hycar_controller PROPERTIES PREFIX "lib")

file(GLOB experiment_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/experiment/*.cpp)
add_library(hycar_experiment ${experiment_sources})
target_link_libraries(hycar_experiment PUBLIC hycar hycar_abi simrob3d PRIVATE ${OpenCV_LIBS})
target_include_directories(hycar_experiment SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
