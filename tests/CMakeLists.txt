find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

# One GoogleTest binary per folder; each folder's *.cpp files are its tests.
function(shadelab_test_binary name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main)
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

shadelab_test_binary(core_tests core shadelab_core)
shadelab_test_binary(render_tests render shadelab_platform)
shadelab_test_binary(cli_tests cli shadelab_cli shadelab_test_support)
shadelab_test_binary(golden_tests golden shadelab_cli shadelab_test_support)

file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
if(BENCH_SOURCES)
  add_executable(shadelab_bench ${BENCH_SOURCES})
  target_link_libraries(shadelab_bench PRIVATE shadelab_cli benchmark::benchmark)
  target_compile_options(shadelab_bench PRIVATE ${SHADELAB_WARNINGS})
  target_compile_definitions(shadelab_bench PRIVATE SHADELAB_EXE="$<TARGET_FILE:shadelab>")
  add_dependencies(shadelab_bench shadelab)
endif()

# The real window under Xvfb (parity with headless, and mouse input through GLFW).
add_executable(compare_images window/compare_images_main.cpp golden/image_compare.cpp)
target_link_libraries(compare_images PRIVATE shadelab_render)
target_include_directories(compare_images PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(compare_images PRIVATE ${SHADELAB_WARNINGS})
add_test(NAME window_under_xvfb
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/window/window_test.sh $<TARGET_FILE:shadelab>
          $<TARGET_FILE:compare_images> ${CMAKE_CURRENT_BINARY_DIR}/window-output)
set_tests_properties(window_under_xvfb PROPERTIES LABELS window TIMEOUT 300 RUN_SERIAL TRUE)

shadelab_test_binary(lessons_tests lessons shadelab_lessons)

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
