# hudlint's language server (hudlint --lsp): a library, so that tests drive it in-process as well as
# through the program over pipes. JSON through nlohmann-json (Debian nlohmann-json3-dev).
find_package(nlohmann_json 3.10 REQUIRED)
add_library(hudsim_lsp STATIC lsp_completion.cpp lsp_definition.cpp lsp_diagnostics.cpp lsp_hover.cpp lsp_server.cpp lsp_text.cpp
            lsp_transport.cpp lsp_uri.cpp lsp_workspace.cpp)
target_include_directories(hudsim_lsp PUBLIC ${HUDSIM_SOURCE_DIR})
target_link_libraries(hudsim_lsp PUBLIC hudsim_dsl nlohmann_json::nlohmann_json fmt::fmt)
