# The layers of app/README.md, each a library that links only the layers it builds on:
# core; render (core); lessons (core and toml++: no GL, no ImGui); ui (render and lessons);
# platform (ui); cli (platform) and the shadelab executable.

configure_file(core/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/shadelab/version.h)

set(CORE_SOURCES
  core/animation.cpp
  core/atomic_file.cpp
  core/camera_control.cpp
  core/code_tags.cpp
  core/colormap.cpp
  core/compare.cpp
  core/culling.cpp
  core/export_paths.cpp
  core/framing.cpp
  core/gif_file.cpp
  core/lighting.cpp
  core/lobe.cpp
  core/mesh.cpp
  core/mesh_loading.cpp
  core/normal_map.cpp
  core/message_text.cpp
  core/normal_matrix_code.cpp
  core/obj_loader.cpp
  core/output_files.cpp
  core/params.cpp
  core/picking.cpp
  core/png_io.cpp
  core/read_file.cpp
  core/recent_files.cpp
  core/shading.cpp
  core/shapes.cpp
  core/space_costs.cpp
  core/spaces.cpp
  core/tangent_frame.cpp
  core/teapot.cpp
  core/teapot_patches.cpp
  core/transforms.cpp
  core/undo_history.cpp
  core/xdg_paths.cpp)
add_library(shadelab_core STATIC ${CORE_SOURCES})
target_include_directories(shadelab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(shadelab_core PUBLIC glm::glm PRIVATE PkgConfig::STB GIF::GIF PNG::PNG)
target_compile_definitions(shadelab_core PUBLIC GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)
target_compile_options(shadelab_core PRIVATE ${SHADELAB_WARNINGS})

set(RENDER_SOURCES
  render/arrow_geometry.cpp
  render/gpu_mesh.cpp
  render/multisample_target.cpp
  render/offscreen_framebuffer.cpp
  render/normal_map_texture.cpp
  render/overlay_renderer.cpp
  render/renderer.cpp
  render/shader_defines.cpp
  render/shader_listing.cpp
  render/shader_program.cpp
  render/shader_source.cpp)
add_library(shadelab_render STATIC ${RENDER_SOURCES})
target_link_libraries(shadelab_render PUBLIC shadelab_core glad)
target_compile_definitions(shadelab_render PRIVATE SHADELAB_SOURCE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
target_compile_options(shadelab_render PRIVATE ${SHADELAB_WARNINGS})

# lessons: the lesson format (TOML), its parser and validator, checks, per-user progress and the
# player, without any drawing (its pane is in ui).
find_package(tomlplusplus REQUIRED)
set(LESSONS_SOURCES
  lessons/check.cpp
  lessons/check_keys.cpp
  lessons/check_parser.cpp
  lessons/claims.cpp
  lessons/lesson.cpp
  lessons/lesson_parser.cpp
  lessons/lesson_paths.cpp
  lessons/lesson_player.cpp
  lessons/lesson_shelf.cpp
  lessons/progress.cpp
  lessons/step_parser.cpp
  lessons/step_writer.cpp
  lessons/step_state_parser.cpp
  lessons/suggest.cpp
  lessons/toml_fields.cpp
  lessons/toml_input.cpp)
add_library(shadelab_lessons STATIC ${LESSONS_SOURCES})
target_link_libraries(shadelab_lessons PUBLIC shadelab_core PRIVATE tomlplusplus::tomlplusplus)
target_compile_options(shadelab_lessons PRIVATE ${SHADELAB_WARNINGS})

# md4c parses lesson Markdown (ui) and turns it into HTML for handouts (cli). Its CMake config is
# unreliable on Debian, pkg-config is not.
pkg_check_modules(MD4C REQUIRED IMPORTED_TARGET md4c)
pkg_check_modules(MD4C_HTML REQUIRED IMPORTED_TARGET md4c-html)

# ui: Dear ImGui over render, with the lesson pane and session over lessons.
set(UI_SOURCES
  ui/animation_export.cpp
  ui/axis_ticks.cpp
  ui/code_pane.cpp
  ui/code_view.cpp
  ui/file_actions.cpp
  ui/file_group.cpp
  ui/fitted_widgets.cpp
  ui/gizmos.cpp
  ui/heatmap_legend.cpp
  ui/help_overlay.cpp
  ui/imgui_session.cpp
  ui/interaction.cpp
  ui/label_layout.cpp
  ui/lab_view.cpp
  ui/lesson_pane.cpp
  ui/lesson_session.cpp
  ui/lobe_plot.cpp
  ui/markdown_blocks.cpp
  ui/markdown_layout.cpp
  ui/markdown_view.cpp
  ui/matrix_view.cpp
  ui/mode_caption.cpp
  ui/panel.cpp
  ui/panel_cache.cpp
  ui/param_widgets.cpp
  ui/picture_export.cpp
  ui/picture_renderer.cpp
  ui/presenter_notes.cpp
  ui/readout_view.cpp
  ui/text_style.cpp
  ui/theme.cpp
  ui/view_framing.cpp
  ui/view_labels.cpp
  ui/view_legend.cpp
  ui/view_text.cpp)
add_library(shadelab_ui STATIC ${UI_SOURCES})
target_link_libraries(shadelab_ui PUBLIC shadelab_render shadelab_lessons imgui_backends PRIVATE PkgConfig::MD4C)
target_compile_options(shadelab_ui PRIVATE ${SHADELAB_WARNINGS})

set(PLATFORM_SOURCES
  platform/headless_context.cpp
  platform/headless_lab.cpp
  platform/monitors.cpp
  platform/notes_window.cpp
  platform/window.cpp)
add_library(shadelab_platform STATIC ${PLATFORM_SOURCES})
target_link_libraries(shadelab_platform PUBLIC shadelab_ui PkgConfig::OSMESA glfw)
target_compile_options(shadelab_platform PRIVATE ${SHADELAB_WARNINGS})

# cli: the command line, parsed by CLI11 (header-only, from Debian).
find_package(CLI11 CONFIG REQUIRED)
set(CLI_SOURCES
  cli/check_lesson_command.cpp
  cli/command_line.cpp
  cli/handout_command.cpp
  cli/handout_html.cpp
  cli/handout_images.cpp
  cli/html_text.cpp
  cli/html_urls.cpp
  cli/lab_options.cpp
  cli/new_lesson_command.cpp
  cli/output_paths.cpp
  cli/params_command.cpp
  cli/record_command.cpp
  cli/render_command.cpp
  cli/report_json.cpp
  cli/script_command.cpp
  cli/script_expect.cpp
  cli/script_input.cpp
  cli/script_parser.cpp
  cli/script_runner.cpp
  cli/shots_command.cpp
  cli/window_command.cpp)
add_library(shadelab_cli STATIC ${CLI_SOURCES})
target_link_libraries(shadelab_cli PUBLIC shadelab_platform nlohmann_json::nlohmann_json CLI11::CLI11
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
