# libFuzzer harnesses, one per input format the user hands naowalk (NAME_fuzz.cpp), each with a
# seed corpus (corpus/NAME/) and the crashes found so far (crashes/NAME/, kept as regressions).
# With NAOWALK_FUZZ (tools/fuzz: clang-14, its own build folder) each is fuzz_NAME, a libFuzzer
# binary; in every other build each is test_fuzz_NAME, which replays both folders once (also in
# the sanitizer run).
set(deps_urdf naowalk_model)
set(deps_mesh naowalk_model)
set(deps_lcm_log naowalk_lcm_io naowalk_lipm)
foreach(name urdf mesh lcm_log)
  set(deps ${deps_${name}})
  if(NAOWALK_FUZZ)
    add_executable(fuzz_${name} ${name}_fuzz.cpp)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${name} PRIVATE ${deps})
  else()
    add_executable(test_fuzz_${name} ${name}_fuzz.cpp replay_main.cpp)
    target_compile_options(test_fuzz_${name} PRIVATE ${NAOWALK_WARNINGS})
    target_link_libraries(test_fuzz_${name} PRIVATE ${deps})
    add_test(NAME test_fuzz_${name}
             COMMAND test_fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                     ${CMAKE_CURRENT_SOURCE_DIR}/crashes/${name}
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(test_fuzz_${name} PROPERTIES LABELS "fuzz;sanitize")
    add_dependencies(naowalk_sanitize_tests test_fuzz_${name})
  endif()
endforeach()
