# The layers of DESIGN.md, each a library that links only the ones below it:
# core -> render -> ui -> lessons -> platform -> cli and the shadelab executable.

configure_file(core/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/shadelab/version.h)

file(GLOB CORE_SOURCES CONFIGURE_DEPENDS core/*.cpp)
add_library(shadelab_core STATIC ${CORE_SOURCES})
target_include_directories(shadelab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(shadelab_core PUBLIC glm::glm)
target_compile_definitions(shadelab_core PUBLIC GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)
target_compile_options(shadelab_core PRIVATE ${SHADELAB_WARNINGS})

file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS render/*.cpp)
add_library(shadelab_render STATIC ${RENDER_SOURCES})
target_link_libraries(shadelab_render PUBLIC shadelab_core glad PkgConfig::STB)
target_compile_definitions(shadelab_render PRIVATE SHADELAB_SOURCE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
target_compile_options(shadelab_render PRIVATE ${SHADELAB_WARNINGS})

# md4c parses lesson Markdown (ui) and turns it into HTML for handouts (cli). Its CMake config is
# unreliable on Debian, pkg-config is not.
pkg_check_modules(MD4C REQUIRED IMPORTED_TARGET md4c)
pkg_check_modules(MD4C_HTML REQUIRED IMPORTED_TARGET md4c-html)

file(GLOB UI_SOURCES CONFIGURE_DEPENDS ui/*.cpp)
add_library(shadelab_ui STATIC ${UI_SOURCES})
target_link_libraries(shadelab_ui PUBLIC shadelab_render imgui_backends PRIVATE PkgConfig::MD4C)
target_compile_options(shadelab_ui PRIVATE ${SHADELAB_WARNINGS})

# lessons: the lesson format (TOML), its parser and validator, checks, per-user progress, and the
# player with its pane (drawn with ui's widgets).
find_package(tomlplusplus REQUIRED)
file(GLOB LESSONS_SOURCES CONFIGURE_DEPENDS lessons/*.cpp)
add_library(shadelab_lessons STATIC ${LESSONS_SOURCES})
target_link_libraries(shadelab_lessons PUBLIC shadelab_ui PRIVATE tomlplusplus::tomlplusplus)
target_compile_options(shadelab_lessons PRIVATE ${SHADELAB_WARNINGS})

file(GLOB PLATFORM_SOURCES CONFIGURE_DEPENDS platform/*.cpp)
add_library(shadelab_platform STATIC ${PLATFORM_SOURCES})
target_link_libraries(shadelab_platform PUBLIC shadelab_lessons PkgConfig::OSMESA glfw)
target_compile_options(shadelab_platform PRIVATE ${SHADELAB_WARNINGS})

file(GLOB CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
list(REMOVE_ITEM CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
add_library(shadelab_cli STATIC ${CLI_SOURCES})
target_link_libraries(shadelab_cli PUBLIC shadelab_platform shadelab_lessons nlohmann_json::nlohmann_json
                                   PRIVATE PkgConfig::MD4C_HTML)
target_compile_options(shadelab_cli PRIVATE ${SHADELAB_WARNINGS})

add_executable(shadelab cli/main.cpp)
target_link_libraries(shadelab PRIVATE shadelab_cli)
target_compile_options(shadelab PRIVATE ${SHADELAB_WARNINGS})
# The shaders travel with the binary (copied on every build), so a build folder works on its own.
add_custom_target(shadelab_shaders ALL
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/shaders ${CMAKE_CURRENT_BINARY_DIR}/shaders
  COMMENT "Copying shaders next to shadelab")
add_dependencies(shadelab shadelab_shaders)
