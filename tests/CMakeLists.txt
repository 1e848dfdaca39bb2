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
    SHADELAB_EXE="$<TARGET_FILE:shadelab>")
  add_dependencies(${name} shadelab)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${folder})
endfunction()

shadelab_test_binary(core_tests core shadelab_core)
shadelab_test_binary(render_tests render shadelab_platform)
shadelab_test_binary(cli_tests cli shadelab_cli)
shadelab_test_binary(golden_tests golden shadelab_cli)

file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
if(BENCH_SOURCES)
  add_executable(shadelab_bench ${BENCH_SOURCES})
  target_link_libraries(shadelab_bench PRIVATE shadelab_cli benchmark::benchmark)
  target_compile_options(shadelab_bench PRIVATE ${SHADELAB_WARNINGS})
  target_compile_definitions(shadelab_bench PRIVATE SHADELAB_EXE="$<TARGET_FILE:shadelab>")
  add_dependencies(shadelab_bench shadelab)
endif()
