# The physics core: a plain library (Model, State, step) that never includes engine/.
file(GLOB_RECURSE PHYSICS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER PHYSICS_SOURCES EXCLUDE REGEX ".*/plugin/.*")
add_library(hudsim_physics STATIC ${PHYSICS_SOURCES})
target_include_directories(hudsim_physics PUBLIC ${HUDSIM_SOURCE_DIR})
target_link_libraries(hudsim_physics PUBLIC hudsim_dsl Eigen3::Eigen PkgConfig::ODE assimp::assimp fmt::fmt)
target_compile_options(hudsim_physics PRIVATE -O3)
# The terrain and the sand field read height maps (hud/image/image_file.h: decoders loaded on first use).
target_link_libraries(hudsim_physics PUBLIC hudsim_image_file)

# The thin adapter that implements the engine's plugin interface over the physics core.
file(GLOB PLUGIN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plugin/*.cpp)
add_library(hudsim_physics_plugin STATIC ${PLUGIN_SOURCES})
target_link_libraries(hudsim_physics_plugin PUBLIC hudsim_physics hudsim_engine)
