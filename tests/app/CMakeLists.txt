# End-to-end checks of the naowalk executable (shell scripts, registered with ctest).
add_test(NAME test_app_plan
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plan_cli_test.sh $<TARGET_FILE:naowalk>)
set_tests_properties(test_app_plan PROPERTIES LABELS "app")
add_test(NAME test_app_sim
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sim_cli_test.sh $<TARGET_FILE:naowalk>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(test_app_sim PROPERTIES LABELS "app;sim")
