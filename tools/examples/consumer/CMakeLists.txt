# A program that uses the installed cecbs package, as another project would.
# Not part of the main build. Build it against an install prefix P:
#   cmake -S tools/examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=P
#   cmake --build build-consumer && build-consumer/cecbs_consumer
cmake_minimum_required(VERSION 3.25)
project(cecbs_consumer LANGUAGES CXX)

# Never -march=native here either: libfcl is built for the baseline ISA and
# mixing Eigen alignment settings across that boundary crashes (README.md).
find_package(cecbs 0.1 REQUIRED)

add_executable(cecbs_consumer main.cpp)
# cecbs::cecbs brings the headers, every module library, their dependencies and C++20.
target_link_libraries(cecbs_consumer PRIVATE cecbs::cecbs)
target_compile_options(cecbs_consumer PRIVATE -Wall -Wextra -Wpedantic)
