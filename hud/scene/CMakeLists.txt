# The 3D scene view: OpenGL 3.3 core through libepoxy, headless through EGL (Mesa's surfaceless
# platform), meshes through assimp. Its own library, so that the HUD library stays OpenCV-only.
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
file(GLOB SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(hudsim_scene STATIC ${SCENE_SOURCES})
target_include_directories(hudsim_scene PUBLIC ${HUDSIM_SOURCE_DIR})
target_link_libraries(hudsim_scene PUBLIC hudsim_hud hudsim_dsl opencv_core Eigen3::Eigen
                      PRIVATE PkgConfig::EPOXY PkgConfig::EGL assimp::assimp ${CMAKE_DL_LIBS})
