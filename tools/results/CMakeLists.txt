# The results database (results_db.h: SQLite, one row per run, WAL) and a trainee's progress
# (results_progress.h: the table and the plot of `hudsim progress`).
find_package(SQLite3 REQUIRED)
add_library(hudsim_results STATIC results_db.cpp results_progress.cpp)
target_include_directories(hudsim_results PUBLIC ${HUDSIM_SOURCE_DIR})
target_link_libraries(hudsim_results PUBLIC SQLite::SQLite3 hudsim_report fmt::fmt)
