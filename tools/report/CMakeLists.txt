# The run report (summary.json, signals.csv, plots, report.html): plain data in, files out.
# Depends on OpenCV, fmt and the language's UTF-8 check (dsl/dsl_utf8.h); no physics, engine or scenario types.
add_library(hudsim_report STATIC run_report.cpp report_json.cpp report_plot.cpp)
target_include_directories(hudsim_report PUBLIC ${HUDSIM_SOURCE_DIR})
target_link_libraries(hudsim_report PUBLIC hudsim_dsl opencv_core opencv_imgproc opencv_imgcodecs opencv_freetype fmt::fmt)
target_compile_definitions(hudsim_report PRIVATE HUDSIM_FONT="${HUDSIM_FONT}")
