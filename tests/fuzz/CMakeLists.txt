# The libFuzzer harnesses, one per reader of files (tests/fuzz/README.md). With SHADELAB_FUZZ (the
# `fuzz` preset: clang, -fsanitize=fuzzer,address,undefined) each is a fuzzer, fuzz_NAME, run by
# `./lab fuzz`; in every other build each is replayed by ctest (fuzz_replay_NAME) over its seeds
# and its regressions, through replay_main.cpp.
set(SHADELAB_FUZZ_HARNESSES state obj lesson script progress recent_files markdown handout_html)
set(fuzz_links_state shadelab_core)
set(fuzz_links_obj shadelab_core)
set(fuzz_links_lesson shadelab_lessons)
set(fuzz_links_script shadelab_cli)
set(fuzz_links_progress shadelab_lessons)
set(fuzz_links_recent_files shadelab_core)
set(fuzz_links_markdown shadelab_ui)
set(fuzz_links_handout_html shadelab_cli)

add_custom_target(fuzz_harnesses)
foreach(name ${SHADELAB_FUZZ_HARNESSES})
  if(SHADELAB_FUZZ)
    set(target fuzz_${name})
    add_executable(${target} fuzz_${name}.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz_harnesses ${target})
  else()
    set(target fuzz_replay_${name})
    add_executable(${target} fuzz_${name}.cpp replay_main.cpp)
    add_test(NAME ${target} COMMAND ${target} ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name}
                                              ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    set_tests_properties(${target} PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
  target_link_libraries(${target} PRIVATE ${fuzz_links_${name}})
  target_compile_options(${target} PRIVATE ${SHADELAB_WARNINGS})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
endforeach()
