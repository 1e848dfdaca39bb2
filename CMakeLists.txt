cmake_minimum_required(VERSION 3.25)
project(ShadeLab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SHADELAB_WERROR "Treat compiler warnings as errors" OFF)
option(SHADELAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHADELAB_FUZZ "Build the libFuzzer harnesses only (clang; ASan and UBSan)" OFF)

if(SHADELAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SHADELAB_FUZZ)
  # Every library is instrumented for coverage; only the harnesses link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(glm REQUIRED)
find_package(glfw3 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(GIF REQUIRED)  # giflib (libgif-dev): animated GIFs (app/core/gif_file.h) and their tests
find_package(PNG REQUIRED)  # libpng (libpng-dev): writing PNG files (app/core/png_io.h)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

add_subdirectory(third_party)

# Warnings for our own code only.
set(SHADELAB_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports false positives for std::string concatenation at -O3 (GCC bug 105329).
  list(APPEND SHADELAB_WARNINGS -Wno-restrict)
endif()
if(SHADELAB_WERROR)
  list(APPEND SHADELAB_WARNINGS -Werror)
endif()

add_subdirectory(app)

if(SHADELAB_FUZZ)
  add_subdirectory(tests/fuzz)
else()
  include(CTest)
  if(BUILD_TESTING)
    add_subdirectory(tests)
  endif()
endif()
