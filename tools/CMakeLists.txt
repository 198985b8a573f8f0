# Command-line tools; each is a thin front end over libhycar.
foreach(tool dxf2grid dxf2topo)
  add_executable(hycar-${tool} ${tool}.cpp)
  target_link_libraries(hycar-${tool} PRIVATE hycar_map_cli)
endforeach()

# Generates the shipped blueprints maps/trinity.dxf and maps/office.dxf (see maps/README.md).
add_executable(hycar-make-maps make_maps.cpp arena3d.cpp office_map.cpp map_drawing.cpp)
target_link_libraries(hycar-make-maps PRIVATE hycar PkgConfig::DXFLIB)

# Draws the corpus of real-style floor plans in tests/data/plans/ (see its manifest.json).
add_executable(hycar-make-plans make_plans.cpp)
target_link_libraries(hycar-make-plans PRIVATE hycar PkgConfig::DXFLIB)

# Extrudes a blueprint into a 3-D world model for SimRob3D (maps/trinity.3ds is made by it).
# assimp's imported target is local to simulator/, where it was found; find it here too.
find_package(assimp REQUIRED)
add_executable(hycar-dxf2model dxf2model.cpp)
target_link_libraries(hycar-dxf2model PRIVATE hycar_map_cli simrob3d assimp::assimp)
