# The declarative content language: lexer, parser, AST, diagnostics, units, schemas, descriptions.
file(GLOB_RECURSE DSL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER DSL_SOURCES EXCLUDE REGEX ".*/fuzz/.*")
add_library(hudsim_dsl STATIC ${DSL_SOURCES})
target_include_directories(hudsim_dsl PUBLIC ${HUDSIM_SOURCE_DIR})
target_link_libraries(hudsim_dsl PUBLIC fmt::fmt)
