# Content images read through OpenCV's decoders loaded on first use (image_file.h says why).
add_library(hudsim_imgcodecs MODULE image_codecs_module.cpp)
target_link_libraries(hudsim_imgcodecs PRIVATE opencv_core opencv_imgcodecs)
set_target_properties(hudsim_imgcodecs PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# Modules opened on first use (lazy_module.h): the decoders here, ODE and assimp in physics/contact.
add_library(hudsim_lazy_module STATIC lazy_module.cpp)
target_include_directories(hudsim_lazy_module PUBLIC ${HUDSIM_SOURCE_DIR})
target_link_libraries(hudsim_lazy_module PRIVATE ${CMAKE_DL_LIBS})

add_library(hudsim_image_file STATIC image_file.cpp)
target_include_directories(hudsim_image_file PUBLIC ${HUDSIM_SOURCE_DIR})
target_link_libraries(hudsim_image_file PUBLIC opencv_core PRIVATE hudsim_lazy_module)
target_compile_definitions(hudsim_image_file PRIVATE HUDSIM_IMAGE_MODULE="$<TARGET_FILE:hudsim_imgcodecs>"
                           HUDSIM_IMAGE_MODULE_NAME="$<TARGET_FILE_NAME:hudsim_imgcodecs>")
# Every program that reads content images needs the module built beside it.
add_dependencies(hudsim_image_file hudsim_imgcodecs)
