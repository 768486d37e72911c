# A project outside quicksand's tree that uses an installed quicksand through find_package:
# it sees only the installed headers and the exported targets.
cmake_minimum_required(VERSION 3.22)
project(quicksand_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(quicksand 0.1 REQUIRED CONFIG)
add_executable(channel_consumer channel.cpp)
target_link_libraries(channel_consumer PRIVATE quicksand::lbm)
