# GENERATED FILE: DO NOT EDIT. Written by gidsym from gidsym/codegen/templates/CMakeLists.txt.j2
# for chain 'full_body' (canonical chain sha256 5e8953f349e9214b5143a5d75de983ae5e173f382d6826135af3d123b39771f8), entry 'quaternion', form 'lean'.
# Edit the chain file or the template and regenerate (gidsym generate) instead.
#
# add_subdirectory() this folder and link full_body; or build it alone:
#   cmake -S . -B build && cmake --build build && ./build/full_body_example example_input.csv

cmake_minimum_required(VERSION 3.10)
project(full_body LANGUAGES C)

add_library(full_body full_body.c full_body_batch.c full_body_derivatives.c full_body_derivatives_batch.c)
set_target_properties(full_body PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_include_directories(full_body PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
if(NOT MSVC)
  target_link_libraries(full_body PUBLIC m)
endif()

add_executable(full_body_example example.c)
set_target_properties(full_body_example PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(full_body_example PRIVATE full_body)

# the self-test (make check's): ctest, or ./build/full_body_check
add_executable(full_body_check full_body_check.c)
set_target_properties(full_body_check PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(full_body_check PRIVATE full_body)
enable_testing()
add_test(NAME full_body_check COMMAND full_body_check)
