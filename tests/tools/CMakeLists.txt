# The Python tools (tools/plot, tools/sweep, tools/reproduce; package tools/naowalk_tools), tested
# with pytest from build/venv. The venv comes from the naowalk_venv fixture (tests/lcm_io); the
# tests run the scripts as a user does and, once it has a walk subcommand, build/naowalk itself.
# Two ctest tests that ctest -j runs side by side: those on a Ray cluster (conftest.ray_cluster,
# started once per pytest session) and the rest.
set(ray_tests test_optimize.py test_ray_executor.py)
set(pytest ${CMAKE_BINARY_DIR}/venv/bin/python -m pytest -q -rs -p no:cacheprovider)
list(TRANSFORM ray_tests PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE ray_paths)
list(TRANSFORM ray_paths PREPEND --ignore= OUTPUT_VARIABLE ray_ignored)
add_test(NAME test_tools_python_ray COMMAND ${pytest} ${ray_paths}
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME test_tools_python COMMAND ${pytest} ${ray_ignored} ${CMAKE_CURRENT_SOURCE_DIR}
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(test_tools_python test_tools_python_ray PROPERTIES
                     ENVIRONMENT "NAOWALK_BUILD=${CMAKE_BINARY_DIR};MPLBACKEND=Agg"
                     FIXTURES_REQUIRED naowalk_venv LABELS tools TIMEOUT 1800 COST 100)
