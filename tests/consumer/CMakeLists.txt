# SPDX-License-Identifier: MIT
# A project outside debond that uses an installed copy (tests/consumer/run.sh):
#   cmake -S tests/consumer -B <dir> -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.25)
project(debond_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(debond 0.1 CONFIG REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE debond::debond)
