# A program that uses Hooke as a library, found with find_package(Hooke).
cmake_minimum_required(VERSION 3.16)
project(hooke_library_example CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
find_package(Hooke REQUIRED)
add_executable(hanging_chain main.cpp)
target_link_libraries(hanging_chain PRIVATE Hooke::hooke)
