# Off-screen rendering (OSMesa, legacy OpenGL), PNG (libpng), meshes (assimp), video (ffmpeg);
# robots from the sim module's URDF model.
pkg_check_modules(osmesa REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(libpng REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(assimp REQUIRED IMPORTED_TARGET assimp)
naowalk_module(render
  SOURCES
    bitmap_font.cpp
    camera.cpp
    colour.cpp
    frame_dir_writer.cpp
    image.cpp
    mesh_loader.cpp
    offscreen_renderer.cpp
    png_writer.cpp
    render_options.cpp
    robot_scene.cpp
    scene_validation.cpp
    triangle_mesh.cpp
    video_writer.cpp
    walk_frame.cpp
    walk_video.cpp
  DEPS naowalk_common naowalk_sim PkgConfig::osmesa PkgConfig::libpng PkgConfig::assimp)
