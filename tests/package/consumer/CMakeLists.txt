# A project of its own that uses an installed marsupial through its CMake package only.
cmake_minimum_required(VERSION 3.22)
project(marsupial_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(marsupial CONFIG REQUIRED)

add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE marsupial::sim)
