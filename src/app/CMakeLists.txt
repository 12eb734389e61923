find_package(CLI11 REQUIRED)
# main.cpp plus one file per subcommand.
file(GLOB NAOWALK_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(naowalk ${NAOWALK_APP_SOURCES})
target_compile_options(naowalk PRIVATE ${NAOWALK_WARNINGS})
target_link_libraries(naowalk PRIVATE naowalk_common naowalk_lipm CLI11::CLI11)
set_target_properties(naowalk PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
