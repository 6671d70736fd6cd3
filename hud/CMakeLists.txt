# HUD: layout + signals + time -> draw primitives -> pixels (OpenCV, FreeType).
file(GLOB HUD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(hudsim_hud STATIC ${HUD_SOURCES})
target_include_directories(hudsim_hud PUBLIC ${HUDSIM_SOURCE_DIR})
# Only the modules the HUD draws with (highgui, which pulls in Qt, is for hudsnap --preview).
target_link_libraries(hudsim_hud PUBLIC hudsim_dsl hudsim_image_file opencv_core opencv_imgproc opencv_freetype fmt::fmt)
target_compile_definitions(hudsim_hud PUBLIC HUDSIM_FONT="${HUDSIM_FONT}")
add_subdirectory(image)
add_subdirectory(scene)
