# GENERATED FILE: DO NOT EDIT. Written by gidsym from gidsym/codegen/templates/CMakeLists.txt.j2
# for chain 'upper_limb' (canonical chain sha256 4880165d24fd406c826c30efe90b4b24e0e7d5ce24e34a8d1abdc94e3d82f392), entry 'quaternion', form 'lean'.
# Edit the chain file or the template and regenerate (gidsym generate) instead.
#
# add_subdirectory() this folder and link upper_limb; or build it alone:
#   cmake -S . -B build && cmake --build build && ./build/upper_limb_example example_input.csv

cmake_minimum_required(VERSION 3.10)
project(upper_limb LANGUAGES C)

add_library(upper_limb upper_limb.c upper_limb_batch.c upper_limb_derivatives.c upper_limb_derivatives_batch.c)
set_target_properties(upper_limb PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_include_directories(upper_limb PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
if(NOT MSVC)
  target_link_libraries(upper_limb PUBLIC m)
endif()

add_executable(upper_limb_example example.c)
set_target_properties(upper_limb_example PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(upper_limb_example PRIVATE upper_limb)

# the self-test (make check's): ctest, or ./build/upper_limb_check
add_executable(upper_limb_check upper_limb_check.c)
set_target_properties(upper_limb_check PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(upper_limb_check PRIVATE upper_limb)
enable_testing()
add_test(NAME upper_limb_check COMMAND upper_limb_check)
