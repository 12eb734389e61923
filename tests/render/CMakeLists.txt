naowalk_module_test(render
  SOURCES
    bitmap_font_test.cpp
    camera_test.cpp
    colour_test.cpp
    frame_dir_writer_test.cpp
    image_test.cpp
    mesh_loader_test.cpp
    offscreen_renderer_test.cpp
    png_writer_test.cpp
    render_options_test.cpp
    scene_validation_test.cpp
    triangle_mesh_test.cpp
    video_writer_test.cpp
  DEPS naowalk_render)
