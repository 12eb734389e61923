cmake_minimum_required(VERSION 3.25)
project(naowalk VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Warnings in project code (never in generated or third-party code). tools/test, and so CI, make
# them errors; a user's build with a newer compiler only prints them.
option(NAOWALK_WERROR "Treat warnings in project code as errors" OFF)
# tools/fuzz's build (clang-14): every target instrumented for libFuzzer, ASan and UBSan, and the
# harnesses of tests/fuzz built as fuzzers instead of replay tests.
option(NAOWALK_FUZZ "Build the libFuzzer harnesses (clang only)" OFF)
if(NAOWALK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "NAOWALK_FUZZ needs clang (tools/fuzz configures clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
set(NAOWALK_WARNINGS -Wall -Wextra -Wpedantic)
if(NAOWALK_WERROR)
  list(APPEND NAOWALK_WARNINGS -Werror)
endif()

# AddressSanitizer and UndefinedBehaviorSanitizer over everything built here (tools/test
# --sanitize, its own build folder). Any UB report stops the binary. Debug information is line
# tables only (-g1 after RelWithDebInfo's -g): reports keep file and line, and the build takes a
# sixth less. -O1 after RelWithDebInfo's -O2, as ASan advises, and precompiled headers
# (naowalk_precompile below): naowalk_sanitize_tests builds in 8.1 min instead of 14.9 on two
# cores, and its tests run as fast (225 s and 221 s). A precompiled header GCC cannot use is an
# error there (CMake's -Winvalid-pch with -Werror), not a silent full parse. GCC 12's flow
# analysis gives false maybe-uninitialized warnings with the sanitizers (inside std::regex), so
# there that one warning is printed but not an error.
option(NAOWALK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(NAOWALK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g1 -O1)
  add_link_options(-fsanitize=address,undefined)
  list(APPEND NAOWALK_WARNINGS -Wno-error=maybe-uninitialized)
endif()

# cmake --install: naowalk in <prefix>/bin, its data (urdf/, the LCM types' .lcm files and Python
# package, the Python tools) in <prefix>/share/naowalk, the LCM types' C++ headers in
# <prefix>/include/naowalk and their jar in <prefix>/share/java. naowalk finds urdf/ there, or next
# to itself: a build folder links urdf to the source's.
include(GNUInstallDirs)
set(NAOWALK_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/naowalk)
if(NOT CMAKE_BINARY_DIR STREQUAL CMAKE_SOURCE_DIR)
  file(CREATE_LINK ${CMAKE_SOURCE_DIR}/urdf ${CMAKE_BINARY_DIR}/urdf SYMBOLIC)
endif()
install(DIRECTORY urdf DESTINATION ${NAOWALK_INSTALL_DATADIR})
install(DIRECTORY tools/naowalk_tools DESTINATION ${NAOWALK_INSTALL_DATADIR}/python
        PATTERN __pycache__ EXCLUDE)
install(FILES tools/python-requirements.txt DESTINATION ${NAOWALK_INSTALL_DATADIR})

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)

enable_testing()
find_path(CATCH2_INCLUDE_DIR catch2/catch.hpp REQUIRED)
add_library(naowalk_catch_main STATIC tests/catch_main.cpp)
target_include_directories(naowalk_catch_main PUBLIC ${CATCH2_INCLUDE_DIR} ${CMAKE_SOURCE_DIR}/tests)
# The sanitizer build parses Eigen, the common standard headers and (in the tests) Catch2 once
# per target set instead of once per file: precompiled headers for the modules and executables
# (src) and for the module tests (test), each built by its own target (naowalk_pch_<kind>) and
# reused by the others. GCC takes one only with the same flags: lcm's carry -pthread
# (_REENTRANT), so the targets linking lcm_io or the LCM types get a copy built with it
# (naowalk_pch_<kind>_pthread). Only there: the normal build compiles each file on its own
# includes, so a missing include still fails.
# naowalk_precompile(TARGET src|test), after TARGET's target_link_libraries: TARGET reuses one.
if(NAOWALK_SANITIZE)
  set(pch_std <algorithm> <array> <cmath> <cstdint> <filesystem> <fstream> <memory> <numbers>
              <optional> <span> <sstream> <string> <string_view> <vector> <Eigen/Core>
              <Eigen/Geometry>)
  file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/naowalk_pch.cpp CONTENT "")
  foreach(pch src test src_pthread test_pthread)
    add_library(naowalk_pch_${pch} OBJECT ${CMAKE_BINARY_DIR}/naowalk_pch.cpp)
    target_link_libraries(naowalk_pch_${pch} PRIVATE Eigen3::Eigen)
    target_compile_options(naowalk_pch_${pch} PRIVATE ${NAOWALK_WARNINGS})
    if(pch MATCHES "^test")
      target_include_directories(naowalk_pch_${pch} PRIVATE ${CATCH2_INCLUDE_DIR})
      target_precompile_headers(naowalk_pch_${pch} PRIVATE <catch2/catch.hpp> ${pch_std})
    else()
      target_precompile_headers(naowalk_pch_${pch} PRIVATE ${pch_std})
    endif()
    if(pch MATCHES "_pthread$")
      target_compile_options(naowalk_pch_${pch} PRIVATE -pthread)
    endif()
  endforeach()
endif()
function(naowalk_precompile target kind)
  if(NAOWALK_SANITIZE)
    get_target_property(links ${target} LINK_LIBRARIES)
    if(naowalk_lcm_io IN_LIST links OR naowalk_lcmtypes IN_LIST links)
      string(APPEND kind _pthread)
    endif()
    target_precompile_headers(${target} REUSE_FROM naowalk_pch_${kind})
  endif()
endfunction()

# Replaces global operator new in the binaries that link it (tests/allocation_counter.hpp).
add_library(naowalk_allocation_counter STATIC tests/allocation_counter.cpp)
target_include_directories(naowalk_allocation_counter PUBLIC ${CMAKE_SOURCE_DIR}/tests)

# The modules, lowest first (README.md, Architecture). A module may use only itself and the
# modules it links; naowalk_module records them for the layering check.
set(NAOWALK_MODULE_ORDER common lipm kinematics ik stability control model sim render lcm_io)

# naowalk_module(NAME SOURCES... [PUBLIC deps...] [PRIVATE deps...])
# One static library per module: src/<name>/*.cpp, public headers in include/naowalk/<name>/.
# Its include path shows only its own headers (a folder build/module_include/<name>/naowalk/
# holding one link to include/naowalk/<name>), so a file that includes a header of a module its
# target does not link, directly or through a PUBLIC dependency, does not compile.
function(naowalk_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(naowalk_${name} STATIC ${ARG_SOURCES})
  set(view ${CMAKE_BINARY_DIR}/module_include/${name})
  file(MAKE_DIRECTORY ${view}/naowalk)
  file(CREATE_LINK ${CMAKE_SOURCE_DIR}/include/naowalk/${name} ${view}/naowalk/${name} SYMBOLIC)
  target_include_directories(naowalk_${name} PUBLIC ${view})
  target_compile_options(naowalk_${name} PRIVATE ${NAOWALK_WARNINGS})
  target_link_libraries(naowalk_${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  naowalk_precompile(naowalk_${name} src)
  set_property(GLOBAL PROPERTY NAOWALK_${name}_PUBLIC ${ARG_PUBLIC})
  set_property(GLOBAL PROPERTY NAOWALK_${name}_PRIVATE ${ARG_PRIVATE})
endfunction()

# The tests of the sanitizer run (tools/test --sanitize) have the label "sanitize"; this target
# builds what they run.
add_custom_target(naowalk_sanitize_tests)

# naowalk_module_test(NAME SOURCES... [DEPS targets...] [LABELS labels...] [PER_FILE])
# One Catch2 executable per module, registered with ctest as test_<name>, part of the sanitizer
# run. Test cases tagged [slow] (minutes under the sanitizers, no code path of their own) are
# left out of the sanitizer run. PER_FILE: one ctest test per source file instead,
# test_<name>_<file> (Catch2's file-name tags, -#), so ctest -j runs a long suite's files side
# by side.
if(NAOWALK_SANITIZE)
  set(NAOWALK_TEST_FILTER "~[slow]")
endif()
function(naowalk_module_test name)
  cmake_parse_arguments(ARG "PER_FILE" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(test_${name} ${ARG_SOURCES})
  target_compile_options(test_${name} PRIVATE ${NAOWALK_WARNINGS})
  target_link_libraries(test_${name} PRIVATE naowalk_catch_main ${ARG_DEPS})
  naowalk_precompile(test_${name} test)
  set(tests)
  if(ARG_PER_FILE)
    foreach(source ${ARG_SOURCES})
      get_filename_component(stem ${source} NAME_WE)
      add_test(NAME test_${name}_${stem}
               COMMAND test_${name} --durations yes "-#" "[#${stem}]${NAOWALK_TEST_FILTER}"
               WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
      list(APPEND tests test_${name}_${stem})
    endforeach()
  else()
    add_test(NAME test_${name} COMMAND test_${name} --durations yes ${NAOWALK_TEST_FILTER}
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set(tests test_${name})
  endif()
  set_tests_properties(${tests} PROPERTIES LABELS "${name};${ARG_LABELS};sanitize")
  add_dependencies(naowalk_sanitize_tests test_${name})
endfunction()

foreach(module ${NAOWALK_MODULE_ORDER} app)
  add_subdirectory(src/${module})
  add_subdirectory(tests/${module})
endforeach()
add_subdirectory(tests/tools)    # pytest of the Python tools in tools/
add_subdirectory(tests/project)  # checks of the project itself: self-contained, layered, formatted
add_subdirectory(tests/bench)
add_subdirectory(tests/fuzz)     # libFuzzer harnesses; their corpora replayed as tests
add_subdirectory(tests/soak)     # the long-run soak (label soak, not in the default run)

include(tests/project/layering.cmake)
naowalk_check_layering()
