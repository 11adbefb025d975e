cmake_minimum_required(VERSION 3.25)
project(Vizir VERSION 0.1.0 LANGUAGES CXX)

# VIZIR_GUI=OFF builds core, the CLI's non-render commands and their tests with no Qt at all:
# that build is the proof that core/ is Qt-free.
option(VIZIR_GUI "Build the Qt GUI, the 3D scene and the osmesa platform plugin" ON)
option(VIZIR_FUZZ "Build the libFuzzer scenario-parser target (needs clang)" OFF)
if(VIZIR_FUZZ)
  # Coverage instrumentation and sanitizers for everything; the libFuzzer main is linked into
  # tests/fuzz's scenario_fuzzer only. See scripts/fuzz.sh.
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VIZIR_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ERFA REQUIRED IMPORTED_TARGET erfa)
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)
pkg_check_modules(PUGIXML REQUIRED IMPORTED_TARGET pugixml)  # CCSDS NDM/XML
find_package(Threads REQUIRED)

if(VIZIR_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Charts Test OpenGL Concurrent
               3DCore 3DRender 3DExtras)
  set(CMAKE_AUTOMOC ON)
endif()

enable_testing()
add_subdirectory(core)
if(VIZIR_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
add_subdirectory(tests)
