# End-to-end checks of the naowalk executable (shell scripts, registered with ctest).
add_test(NAME test_app_plan
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plan_cli_test.sh $<TARGET_FILE:naowalk>)
set_tests_properties(test_app_plan PROPERTIES LABELS "app;sanitize")
add_test(NAME test_app_sim
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sim_cli_test.sh $<TARGET_FILE:naowalk>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(test_app_sim PROPERTIES LABELS "app;sim;sanitize")
add_dependencies(naowalk_sanitize_tests naowalk)

# `naowalk render` end to end (Catch2 running the built executable on synthetic LCM logs).
naowalk_module_test(app SOURCES render_command_test.cpp
                    DEPS naowalk_lcm_io naowalk_render naowalk_sim)
target_include_directories(test_app PRIVATE ${CMAKE_SOURCE_DIR}/tests/render)
target_compile_definitions(test_app PRIVATE NAOWALK_EXE="$<TARGET_FILE:naowalk>"
                                            NAOWALK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(test_app naowalk)

# `naowalk walk` end to end (Catch2 running the built executable): tag and label "walk".
# One ctest test per file (test_walk_<file>): the walks are most of the sanitizer run's time.
naowalk_module_test(walk SOURCES walk_command_test.cpp balance_walk_test.cpp walk_video_end_test.cpp
                    DEPS naowalk_lcm_io naowalk_render LABELS app PER_FILE)
# The longest first (ctest's cost, where it has no times of its own yet): 150 s and 100 s of the
# sanitizer run, against a minute for any other test.
set_tests_properties(test_walk_walk_command_test test_walk_balance_walk_test PROPERTIES COST 100)
target_include_directories(test_walk PRIVATE ${CMAKE_SOURCE_DIR}/tests/render)
target_compile_definitions(test_walk PRIVATE NAOWALK_EXE="$<TARGET_FILE:naowalk>"
                                             NAOWALK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(test_walk naowalk)

# The walk loop itself (src/app/walk_loop.cpp, built into the test): a divergence mid-walk.
naowalk_module_test(app_walk_loop SOURCES walk_loop_test.cpp ${CMAKE_SOURCE_DIR}/src/app/walk_loop.cpp
                    DEPS naowalk_control naowalk_sim naowalk_lcm_io naowalk_stability)
target_include_directories(test_app_walk_loop PRIVATE ${CMAKE_SOURCE_DIR}/src/app)

# `cmake --install` into a temporary prefix, the installed naowalk walking from a temporary folder.
add_test(NAME test_app_install
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(test_app_install PROPERTIES LABELS "app" TIMEOUT 300)
