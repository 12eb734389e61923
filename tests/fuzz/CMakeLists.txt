# libFuzzer harnesses, one per input format the user hands naowalk (NAME_fuzz.cpp), each with a
# seed corpus (corpus/NAME/) and the crashes found so far (crashes/NAME/, kept as regressions).
# With NAOWALK_FUZZ (tools/fuzz: clang-14, its own build folder) each is fuzz_NAME, a libFuzzer
# binary; in every other build each is test_fuzz_NAME, which replays both folders once (also in
# the sanitizer run).
set(deps_urdf naowalk_model)
set(deps_mesh naowalk_model)
set(deps_lcm_log naowalk_lcm_io naowalk_lipm)
# The config reader is part of the executable: its source is built into the harness.
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
# It checks a [balance] table's keys against the balance walk's settings (balance_settings).
set(deps_config naowalk_common naowalk_control CLI11::CLI11 tomlplusplus::tomlplusplus)
set(sources_config ${CMAKE_SOURCE_DIR}/src/app/config_file.cpp
                   ${CMAKE_SOURCE_DIR}/src/app/balance_settings.cpp)
foreach(name urdf mesh lcm_log config)
  if(NAOWALK_FUZZ)
    set(target fuzz_${name})
    add_executable(${target} ${name}_fuzz.cpp ${sources_${name}})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    set(target test_fuzz_${name})
    add_executable(${target} ${name}_fuzz.cpp replay_main.cpp ${sources_${name}})
    target_compile_options(${target} PRIVATE ${NAOWALK_WARNINGS})
    add_test(NAME ${target}
             COMMAND ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                     ${CMAKE_CURRENT_SOURCE_DIR}/crashes/${name}
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(${target} PROPERTIES LABELS "fuzz;sanitize")
    add_dependencies(naowalk_sanitize_tests ${target})
  endif()
  target_link_libraries(${target} PRIVATE ${deps_${name}})
  naowalk_precompile(${target} src)
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR}/src/app)
endforeach()
