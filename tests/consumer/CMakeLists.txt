# A program outside Vizir built against the installed core: find_package(Vizir), Vizir::core.
# ctest layers.install_consumer installs the build into a fresh prefix and builds this with it:
#   cmake -S tests/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.25)
project(VizirConsumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(Vizir 0.1 REQUIRED)
add_executable(vizir_consumer main.cpp)
target_link_libraries(vizir_consumer PRIVATE Vizir::core)
