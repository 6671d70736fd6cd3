# The physics core: a plain library (Model, State, step) that never includes engine/.
file(GLOB_RECURSE PHYSICS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER PHYSICS_SOURCES EXCLUDE REGEX ".*/plugin/.*")
list(FILTER PHYSICS_SOURCES EXCLUDE REGEX ".*_module\\.cpp$")
add_library(hudsim_physics STATIC ${PHYSICS_SOURCES})
target_include_directories(hudsim_physics PUBLIC ${HUDSIM_SOURCE_DIR})
target_link_libraries(hudsim_physics PUBLIC hudsim_dsl Eigen3::Eigen fmt::fmt PRIVATE hudsim_lazy_module)
target_compile_options(hudsim_physics PRIVATE -O3)

# ODE (the contact broadphase) and assimp (meshes) as modules opened on first use
# (hud/image/lazy_module.h): a program whose machine has no contact boxes or meshes never loads
# them, and none pays for them at start-up.
function(hudsim_physics_module name source library)
  add_library(${name} MODULE ${source})
  target_include_directories(${name} PRIVATE ${HUDSIM_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${library})
  target_compile_options(${name} PRIVATE -O3)
  set_target_properties(${name} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
  add_dependencies(hudsim_physics ${name})  # every program that links the physics needs them beside it
endfunction()
hudsim_physics_module(hudsim_ode contact/contact_ode_module.cpp PkgConfig::ODE)
hudsim_physics_module(hudsim_assimp contact/contact_mesh_module.cpp assimp::assimp)
target_compile_definitions(hudsim_physics PRIVATE
  HUDSIM_ODE_MODULE="$<TARGET_FILE:hudsim_ode>" HUDSIM_ODE_MODULE_NAME="$<TARGET_FILE_NAME:hudsim_ode>"
  HUDSIM_MESH_MODULE="$<TARGET_FILE:hudsim_assimp>" HUDSIM_MESH_MODULE_NAME="$<TARGET_FILE_NAME:hudsim_assimp>")
# The terrain and the sand field read height maps (hud/image/image_file.h: decoders loaded on first use).
target_link_libraries(hudsim_physics PUBLIC hudsim_image_file)

# The thin adapter that implements the engine's plugin interface over the physics core.
file(GLOB PLUGIN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plugin/*.cpp)
add_library(hudsim_physics_plugin STATIC ${PLUGIN_SOURCES})
target_link_libraries(hudsim_physics_plugin PUBLIC hudsim_physics hudsim_engine)
