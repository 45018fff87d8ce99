# GENERATED FILE: DO NOT EDIT. Written by gidsym from gidsym/codegen/templates/CMakeLists.txt.j2
# for chain 'lower_limb' (canonical chain sha256 cd905ee0aa86b9974bc7e711643ea75be9d7a86171dd22e1c6481ddf189fb795), entry 'quaternion', form 'lean'.
# Edit the chain file or the template and regenerate (gidsym generate) instead.
#
# add_subdirectory() this folder and link lower_limb; or build it alone:
#   cmake -S . -B build && cmake --build build && ./build/lower_limb_example example_input.csv

cmake_minimum_required(VERSION 3.10)
project(lower_limb LANGUAGES C)

add_library(lower_limb lower_limb.c lower_limb_batch.c lower_limb_derivatives.c lower_limb_derivatives_batch.c)
set_target_properties(lower_limb PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_include_directories(lower_limb PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
if(NOT MSVC)
  target_link_libraries(lower_limb PUBLIC m)
endif()

add_executable(lower_limb_example example.c)
set_target_properties(lower_limb_example PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(lower_limb_example PRIVATE lower_limb)

# the self-test (make check's): ctest, or ./build/lower_limb_check
add_executable(lower_limb_check lower_limb_check.c)
set_target_properties(lower_limb_check PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(lower_limb_check PRIVATE lower_limb)
enable_testing()
add_test(NAME lower_limb_check COMMAND lower_limb_check)
