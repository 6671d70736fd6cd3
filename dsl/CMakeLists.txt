# The declarative content language: lexer, parser, AST, diagnostics, units, schemas, descriptions.
file(GLOB_RECURSE DSL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER DSL_SOURCES EXCLUDE REGEX ".*/tools/.*")
# The objects are built once (hudsim_dsl_objects); `hudsim_dsl` links them whole into every
# consumer so that schema fragments registering themselves from static initializers are kept.
add_library(hudsim_dsl_objects STATIC ${DSL_SOURCES})
target_include_directories(hudsim_dsl_objects PUBLIC ${HUDSIM_SOURCE_DIR})
target_link_libraries(hudsim_dsl_objects PUBLIC fmt::fmt Eigen3::Eigen)
add_library(hudsim_dsl INTERFACE)
target_link_libraries(hudsim_dsl INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,hudsim_dsl_objects>")

# The generated language reference: `cmake --build build --target dsl_reference` rewrites
# dsl/REFERENCE.md from the schema tables; tests/dsl/reference_test.cpp checks it is up to date.
add_executable(dsl_reference_gen tools/dsl_reference_main.cpp)
target_link_libraries(dsl_reference_gen PRIVATE hudsim_dsl)
add_custom_target(dsl_reference
  COMMAND dsl_reference_gen ${CMAKE_CURRENT_SOURCE_DIR}/REFERENCE.md
  DEPENDS dsl_reference_gen
  COMMENT "Generating dsl/REFERENCE.md from the schema tables")
