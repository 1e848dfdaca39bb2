find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

# One GoogleTest binary per folder: shadelab_test_binary(NAME FOLDER SOURCES... LINKS libraries...)
function(shadelab_test_binary name folder)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "SOURCES;LINKS")
  list(TRANSFORM arg_SOURCES PREPEND ${folder}/)
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LINKS} GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${SHADELAB_WARNINGS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    SHADELAB_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    SHADELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SHADELAB_EXE="$<TARGET_FILE:shadelab>"
    SHADELAB_GOLDEN_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/golden-output")
  add_dependencies(${name} shadelab)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${folder})
endfunction()

# Running the real shadelab executable, for the tests that drive it as a user would.
add_library(shadelab_test_support STATIC support/run_process.cpp)
target_include_directories(shadelab_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(shadelab_test_support PRIVATE ${SHADELAB_WARNINGS})

shadelab_test_binary(core_tests core
  SOURCES
    test_animation.cpp
    test_atomic_file.cpp
    test_camera_control.cpp
    test_compare.cpp
    test_culling.cpp
    test_export_paths.cpp
    test_gif_file.cpp
    test_lighting.cpp
    test_lobe.cpp
    test_mesh.cpp
    test_normal_map.cpp
    test_message_text.cpp
    test_normal_matrix_code.cpp
    test_obj_loader.cpp
    test_output_files.cpp
    test_params.cpp
    test_picking.cpp
    test_png_io.cpp
    test_read_file.cpp
    test_recent_files.cpp
    test_space_costs.cpp
    test_spaces.cpp
    test_transforms.cpp
    test_undo_history.cpp
  LINKS shadelab_core GIF::GIF)
shadelab_test_binary(render_tests render
  SOURCES
    test_agreement.cpp
    test_axis_ticks.cpp
    test_code_listing.cpp
    test_file_actions.cpp
    test_gizmos.cpp
    test_glyph_coverage.cpp
    test_heatmap.cpp
    test_lab_view.cpp
    test_label_layout.cpp
    test_lesson_reload.cpp
    test_markdown_blocks.cpp
    test_markdown_view.cpp
    test_mode_caption.cpp
    test_overlays.cpp
    test_panel.cpp
    test_picture_export.cpp
    test_shader_contract.cpp
    test_shader_errors.cpp
    test_step_texts.cpp
    test_surface_variants.cpp
    test_text_fits.cpp
    test_uniforms.cpp
    test_view_layout.cpp
  LINKS shadelab_platform GIF::GIF)
shadelab_test_binary(cli_tests cli
  SOURCES
    cli_fixture.cpp
    test_check_lesson.cpp
    test_command_line.cpp
    test_handout.cpp
    test_lesson_options.cpp
    test_messages.cpp
    test_new_lesson.cpp
    test_normal_map_files.cpp
    test_obj_errors.cpp
    test_options.cpp
    test_record.cpp
    test_render_output.cpp
    test_run_process.cpp
    test_script.cpp
    test_set_errors.cpp
    test_shots.cpp
    test_state_files.cpp
    test_untrusted_files.cpp
    test_window_options.cpp
  LINKS shadelab_cli shadelab_test_support GIF::GIF)
shadelab_test_binary(golden_tests golden
  SOURCES
    golden_support.cpp
    golden_test.cpp
    image_compare.cpp
    test_image_compare.cpp
    test_lesson_goldens.cpp
    test_record_goldens.cpp
  LINKS shadelab_cli shadelab_test_support GIF::GIF)

add_executable(shadelab_bench bench/render_bench.cpp)
target_link_libraries(shadelab_bench PRIVATE shadelab_cli benchmark::benchmark)
target_compile_options(shadelab_bench PRIVATE ${SHADELAB_WARNINGS})
target_compile_definitions(shadelab_bench PRIVATE SHADELAB_EXE="$<TARGET_FILE:shadelab>")
add_dependencies(shadelab_bench shadelab)

# The bare floors (bench/floor_scene.h) and ShadeLab run next to them (bench/versus_floor.cpp).
add_library(floor_scene STATIC bench/floor_scene.cpp)
target_link_libraries(floor_scene PUBLIC shadelab_core glad)
add_executable(floor_window bench/floor_window.cpp)
target_link_libraries(floor_window PRIVATE floor_scene glfw)
add_executable(floor_headless bench/floor_headless.cpp)
target_link_libraries(floor_headless PRIVATE floor_scene PkgConfig::OSMESA)
add_executable(shadelab_versus_floor bench/versus_floor.cpp)
target_compile_definitions(shadelab_versus_floor PRIVATE
  SHADELAB_EXE="$<TARGET_FILE:shadelab>" SHADELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FLOOR_WINDOW_EXE="$<TARGET_FILE:floor_window>" FLOOR_HEADLESS_EXE="$<TARGET_FILE:floor_headless>")
add_dependencies(shadelab_versus_floor shadelab floor_window floor_headless)
foreach(target floor_scene floor_window floor_headless shadelab_versus_floor)
  target_compile_options(${target} PRIVATE ${SHADELAB_WARNINGS})
endforeach()

# The real window under Xvfb (parity with headless, and mouse input through GLFW).
add_executable(compare_images window/compare_images_main.cpp golden/image_compare.cpp)
target_link_libraries(compare_images PRIVATE shadelab_core)
target_include_directories(compare_images PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(compare_images PRIVATE ${SHADELAB_WARNINGS})

# window_test(NAME SCRIPT ARGS...): tests/window/SCRIPT run on the shadelab executable and ARGS,
# alone (each opens its own Xvfb and watches the screen), within 180 s.
function(window_test name script)
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/window/${script} $<TARGET_FILE:shadelab> ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS window TIMEOUT 180 RUN_SERIAL TRUE)
endfunction()

window_test(window_under_xvfb window_test.sh $<TARGET_FILE:compare_images> ${CMAKE_CURRENT_BINARY_DIR}/window-output)
set_tests_properties(window_under_xvfb PROPERTIES TIMEOUT 300)
window_test(presenter_under_xvfb presenter_test.sh
  ${PROJECT_SOURCE_DIR}/lessons/03-blinn-phong-halfway.toml
  ${CMAKE_CURRENT_SOURCE_DIR}/data/lessons/good/long-teacher-notes.toml ${CMAKE_CURRENT_BINARY_DIR}/presenter-output)
window_test(undo_under_xvfb undo_test.sh ${CMAKE_CURRENT_BINARY_DIR}/undo-output)
window_test(reload_under_xvfb reload_test.sh ${CMAKE_CURRENT_BINARY_DIR}/reload-output)
window_test(code_pane_under_xvfb code_pane_test.sh ${CMAKE_CURRENT_BINARY_DIR}/code-pane-output)
window_test(tangent_space_under_xvfb tangent_space_test.sh ${CMAKE_CURRENT_BINARY_DIR}/tangent-space-output)
window_test(lights_under_xvfb lights_test.sh ${CMAKE_CURRENT_BINARY_DIR}/lights-output)
window_test(files_under_xvfb files_test.sh $<TARGET_FILE:compare_images> ${CMAKE_CURRENT_BINARY_DIR}/files-output)
window_test(drop_under_xvfb drop_test.sh
  ${PROJECT_SOURCE_DIR}/lessons/models/cube-shared-normals.obj
  ${PROJECT_SOURCE_DIR}/lessons/03-blinn-phong-halfway.toml ${CMAKE_CURRENT_BINARY_DIR}/drop-output)

# A handout printed to PDF by a real browser (headless chromium), its pages checked with poppler.

add_test(NAME handout_in_chromium
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/print/handout_print_test.sh $<TARGET_FILE:shadelab>
          ${PROJECT_SOURCE_DIR}/lessons/06-normal-matrix.toml ${CMAKE_CURRENT_BINARY_DIR}/print-output)
set_tests_properties(handout_in_chromium PROPERTIES LABELS browser TIMEOUT 120)

shadelab_test_binary(lessons_tests lessons
  SOURCES
    test_apply_step.cpp
    test_check.cpp
    test_lesson_parser.cpp
    test_lesson_paths.cpp
    test_lesson_player.cpp
    test_lesson_numbers.cpp
    test_lesson_shelf.cpp
    test_progress.cpp
    test_progress_killed.cpp
    test_shipped_lessons.cpp
    test_step_writer.cpp
    test_untrusted_toml.cpp
  LINKS shadelab_lessons)

# The fuzz harnesses replayed over their seeds and regressions (tests/fuzz/README.md).
add_subdirectory(fuzz)

# --- Test scripts (tests/scripts/*.script, see tests/scripts/README.md) ------------------------
# Each script walks lessons or the view through the real input path with `shadelab script`; its
# captures go to script-output/ in the build folder, to look at.
file(GLOB SHADELAB_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/*.script)
foreach(script ${SHADELAB_SCRIPTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME script_${name}
    COMMAND $<TARGET_FILE:shadelab> script ${script} --out-dir ${CMAKE_CURRENT_BINARY_DIR}/script-output)
  set_tests_properties(script_${name} PROPERTIES LABELS script TIMEOUT 120)
endforeach()
