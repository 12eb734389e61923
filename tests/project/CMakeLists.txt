# Checks of the project itself (label "project"). The layering of the modules is checked at
# configure time (layering.cmake, called from the top-level CMakeLists.txt).

# No references to material outside the repository, nor to issue numbers.
add_test(NAME test_project_self_contained
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/self_contained_test.sh ${CMAKE_SOURCE_DIR})

# The renderer draws the robot without physics: its test binary has no Bullet library.
add_test(NAME test_project_render_without_bullet
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/links_without_test.sh Bullet
                 $<TARGET_FILE:test_render> $<TARGET_FILE:test_model>)

set_tests_properties(test_project_self_contained test_project_render_without_bullet
                     PROPERTIES LABELS project)

# The C++ sources follow .clang-format: clang-format --dry-run -Werror on every *.cpp and *.hpp.
add_test(NAME test_project_format
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/format_test.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(test_project_format PROPERTIES LABELS project)
