cmake_minimum_required(VERSION 3.25)
project(naowalk VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Warnings are errors in project code (never in generated or third-party code).
set(NAOWALK_WARNINGS -Wall -Wextra -Wpedantic -Werror)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)

enable_testing()
find_path(CATCH2_INCLUDE_DIR catch2/catch.hpp REQUIRED)
add_library(naowalk_catch_main STATIC tests/catch_main.cpp)
target_include_directories(naowalk_catch_main PUBLIC ${CATCH2_INCLUDE_DIR} ${CMAKE_SOURCE_DIR}/tests)
# Replaces global operator new in the binaries that link it (tests/allocation_counter.hpp).
add_library(naowalk_allocation_counter STATIC tests/allocation_counter.cpp)
target_include_directories(naowalk_allocation_counter PUBLIC ${CMAKE_SOURCE_DIR}/tests)

# naowalk_module(NAME SOURCES... [DEPS targets...])
# One library per module: src/<name>/*.cpp, headers in include/naowalk/<name>/.
function(naowalk_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(naowalk_${name} STATIC ${ARG_SOURCES})
  target_include_directories(naowalk_${name} PUBLIC ${CMAKE_SOURCE_DIR}/include)
  target_compile_options(naowalk_${name} PRIVATE ${NAOWALK_WARNINGS})
  target_link_libraries(naowalk_${name} PUBLIC ${ARG_DEPS})
endfunction()

# naowalk_module_test(NAME SOURCES... [DEPS targets...] [LABELS labels...])
# One Catch2 executable per module, registered with ctest as test_<name>.
function(naowalk_module_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(test_${name} ${ARG_SOURCES})
  target_compile_options(test_${name} PRIVATE ${NAOWALK_WARNINGS})
  target_link_libraries(test_${name} PRIVATE naowalk_catch_main ${ARG_DEPS})
  add_test(NAME test_${name} COMMAND test_${name} --durations yes
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(test_${name} PROPERTIES LABELS "${name};${ARG_LABELS}")
endfunction()

# Modules in dependency order (DESIGN.md §1): each only links those listed before it.
foreach(module common lipm kinematics ik stability lcm_io control sim render app)
  if(EXISTS ${CMAKE_SOURCE_DIR}/src/${module}/CMakeLists.txt)
    add_subdirectory(src/${module})
  endif()
  if(EXISTS ${CMAKE_SOURCE_DIR}/tests/${module}/CMakeLists.txt)
    add_subdirectory(tests/${module})
  endif()
endforeach()
if(EXISTS ${CMAKE_SOURCE_DIR}/tests/tools/CMakeLists.txt)
  add_subdirectory(tests/tools)  # pytest of the Python tools in tools/
endif()
if(EXISTS ${CMAKE_SOURCE_DIR}/tests/bench/CMakeLists.txt)
  add_subdirectory(tests/bench)
endif()
