# End-to-end checks of the naowalk executable (shell scripts, registered with ctest).
add_test(NAME test_app_plan
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plan_cli_test.sh $<TARGET_FILE:naowalk>)
set_tests_properties(test_app_plan PROPERTIES LABELS "app")
