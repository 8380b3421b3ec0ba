# A hanimkit plugin built out of tree against an installed SDK:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/hanimkit/prefix && cmake --build build
#   hanimkit --plugin-path build run my-pipeline.yaml
cmake_minimum_required(VERSION 3.18)
project(hanimkit_template_plugin LANGUAGES C)
set(CMAKE_C_STANDARD 11)

find_package(hanimkit 0.1 REQUIRED)

# hanimkit_add_plugin() makes a MODULE library that exports only the entry symbol, and installs
# it into hanimkit's plugin folder. OUTPUT_DIRECTORY keeps the .so easy to find after a build.
hanimkit_add_plugin(template_stats SOURCES template_stats.c LIBRARIES m
                    OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/plugins")
