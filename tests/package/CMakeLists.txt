# A separate project that uses an installed rigid, as a user would.
cmake_minimum_required(VERSION 3.25)
project(rigid_package_test LANGUAGES CXX)

find_package(rigid 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE rigid::rigid)
