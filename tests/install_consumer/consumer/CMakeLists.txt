cmake_minimum_required(VERSION 3.16)
project(lynxstack_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(lynxstack 0.1 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE lynxstack::core lynxstack::sim lynxstack::estimators
  lynxstack::ocp)
