# SPDX-License-Identifier: Apache-2.0
# tests/consumer/CMakeLists.txt — a separate project that uses an installed lanecast the way an
# embedder does: find_package(lanecast CONFIG REQUIRED), no lanecast flags of its own (C++20
# comes from lanecast::lanecast; the program is built for plain x86-64). run.sh drives it.
cmake_minimum_required(VERSION 3.25)
project(lanecast_consumer LANGUAGES CXX)

find_package(lanecast 0.1 CONFIG REQUIRED COMPONENTS scene_json)
find_package(Threads REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE lanecast::lanecast lanecast::scene_json Threads::Threads)
