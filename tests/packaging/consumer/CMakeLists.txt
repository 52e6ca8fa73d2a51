# A program of someone else's: it uses the TASP core through the installed
# CMake package only (tests/packaging/run.sh points CMAKE_PREFIX_PATH at an
# unpacked tasp-dev .deb; with the package installed nothing is needed).
cmake_minimum_required(VERSION 3.25)
project(tasp_consumer LANGUAGES CXX)

find_package(tasp 0.1 REQUIRED)

add_executable(tasp_consumer main.cpp)
target_compile_features(tasp_consumer PRIVATE cxx_std_20)
target_link_libraries(tasp_consumer PRIVATE tasp::tamp)
