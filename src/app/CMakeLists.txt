find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)  # --config files (config_file.cpp)
# main.cpp plus one file per subcommand.
file(GLOB NAOWALK_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(NAOWALK_APP_LINKS naowalk_common naowalk_lipm naowalk_kinematics naowalk_ik naowalk_stability
                      naowalk_control naowalk_model naowalk_sim naowalk_render naowalk_lcm_io)
add_executable(naowalk ${NAOWALK_APP_SOURCES})
target_compile_options(naowalk PRIVATE ${NAOWALK_WARNINGS})
target_link_libraries(naowalk PRIVATE ${NAOWALK_APP_LINKS} CLI11::CLI11 tomlplusplus::tomlplusplus)
set_property(GLOBAL PROPERTY NAOWALK_app_PRIVATE ${NAOWALK_APP_LINKS})
naowalk_precompile(naowalk src)
target_compile_definitions(naowalk PRIVATE NAOWALK_VERSION="${PROJECT_VERSION}")
set_target_properties(naowalk PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# The data folder as seen from the executable's, for an installed naowalk (data_file.hpp).
file(RELATIVE_PATH data_from_bin /${CMAKE_INSTALL_BINDIR} /${NAOWALK_INSTALL_DATADIR})
target_compile_definitions(naowalk PRIVATE NAOWALK_DATA_FROM_BIN="${data_from_bin}")
install(TARGETS naowalk RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
