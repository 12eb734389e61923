naowalk_module_test(render
  SOURCES
    background_walk_video_test.cpp
    bitmap_font_test.cpp
    camera_test.cpp
    colour_test.cpp
    frame_dir_writer_test.cpp
    image_test.cpp
    frame_schedule_test.cpp
    offscreen_renderer_test.cpp
    osmesa_api_test.cpp
    png_writer_test.cpp
    primitive_meshes_test.cpp
    render_options_test.cpp
    robot_scene_test.cpp
    scene_validation_test.cpp
    video_writer_test.cpp
    walk_frame_test.cpp
    walk_video_test.cpp
    yuv420_test.cpp
  DEPS naowalk_render)
# The NAO model of the source tree for the robot scenes.
target_compile_definitions(test_render PRIVATE NAOWALK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The module's own loader of libOSMesa (src/render/osmesa_api.hpp).
target_include_directories(test_render PRIVATE ${CMAKE_SOURCE_DIR}/src/render)
