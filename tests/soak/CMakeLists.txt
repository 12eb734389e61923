# The long-run soak: two 1000-step walks side by side (about 5 minutes on 2 cores). Label "soak";
# tools/test leaves it out unless asked for (tools/test -L soak).
add_test(NAME test_soak
         COMMAND ${CMAKE_BINARY_DIR}/venv/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/soak_test.py
                 $<TARGET_FILE:naowalk> 1000
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(test_soak PROPERTIES LABELS "soak" FIXTURES_REQUIRED naowalk_venv TIMEOUT 1800)
