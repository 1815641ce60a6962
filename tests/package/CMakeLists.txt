# A separate project that uses an installed rigid, as a user would.
cmake_minimum_required(VERSION 3.25)
project(rigid_package_test LANGUAGES CXX)

find_package(rigid 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE rigid::rigid)

# Plain find_package(rigid) brings no Ceres: the ceres component's target is not defined.
if(TARGET rigid::ceres)
  message(FATAL_ERROR "find_package(rigid) without components defined rigid::ceres")
endif()

# The ceres component, when the rigid under test was built with Ceres.
option(RIGID_PACKAGE_TEST_CERES "Also build the consumer of the ceres component" OFF)
if(RIGID_PACKAGE_TEST_CERES)
  find_package(rigid 0.1 REQUIRED COMPONENTS ceres)
  add_executable(consumer_ceres main_ceres.cpp)
  target_link_libraries(consumer_ceres PRIVATE rigid::ceres)
endif()
