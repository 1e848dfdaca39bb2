find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB CORE_TEST_SOURCES CONFIGURE_DEPENDS core/*.cpp)
add_executable(core_tests ${CORE_TEST_SOURCES})
target_link_libraries(core_tests PRIVATE shadelab_core GTest::gtest_main)
target_compile_options(core_tests PRIVATE ${SHADELAB_WARNINGS})
target_compile_definitions(core_tests PRIVATE SHADELAB_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 30)
