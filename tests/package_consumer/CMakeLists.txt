# A project outside the cdsp tree that uses the installed package: a small
# program of its own, and cdsp's embedding example built from its source.
cmake_minimum_required(VERSION 3.16)
project(cdsp_package_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(cdsp 0.1 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE cdsp::cdsp)
add_executable(embed_in_problem "${EMBED_EXAMPLE}")
target_link_libraries(embed_in_problem PRIVATE cdsp::cdsp)
