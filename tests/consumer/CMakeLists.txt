# A user's project: finds the installed staircast package and traces one ray.
cmake_minimum_required(VERSION 3.16)
project(staircast_consumer LANGUAGES CXX)
find_package(staircast REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE staircast::staircast)
