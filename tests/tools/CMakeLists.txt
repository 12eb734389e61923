# The Python tools (tools/plot, tools/sweep, tools/reproduce; package tools/naowalk_tools), tested
# with pytest from build/venv. The venv comes from the naowalk_venv fixture (tests/lcm_io); the
# tests run the scripts as a user does and, once it has a walk subcommand, build/naowalk itself.
add_test(NAME test_tools_python
         COMMAND ${CMAKE_BINARY_DIR}/venv/bin/python -m pytest -q -rs -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(test_tools_python PROPERTIES
                     ENVIRONMENT "NAOWALK_BUILD=${CMAKE_BINARY_DIR};MPLBACKEND=Agg"
                     FIXTURES_REQUIRED naowalk_venv LABELS tools TIMEOUT 1800)
