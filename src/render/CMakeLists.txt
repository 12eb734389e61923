# Off-screen rendering (OSMesa, legacy OpenGL), PNG (libpng), video (ffmpeg, a separate process);
# robots from the model module's URDF description and meshes. No physics: render does not link
# Bullet.
pkg_check_modules(osmesa REQUIRED osmesa)
# libOSMesa is loaded when the first renderer is made, not linked (osmesa_api.hpp): by its
# run-time name, the SONAME of the library pkg-config names.
find_library(osmesa_library NAMES ${osmesa_LIBRARIES} HINTS ${osmesa_LIBRARY_DIRS} REQUIRED)
execute_process(COMMAND ${CMAKE_OBJDUMP} -p ${osmesa_library} OUTPUT_VARIABLE osmesa_headers
                COMMAND_ERROR_IS_FATAL ANY)
if(NOT osmesa_headers MATCHES "SONAME +([^\n]+)")
  message(FATAL_ERROR "${osmesa_library} has no SONAME (objdump -p)")
endif()
set(osmesa_soname ${CMAKE_MATCH_1})
pkg_check_modules(libpng REQUIRED IMPORTED_TARGET libpng)
find_package(Threads REQUIRED)  # BackgroundWalkVideo's worker
naowalk_module(render
  SOURCES
    background_walk_video.cpp
    bitmap_font.cpp
    camera.cpp
    colour.cpp
    frame_dir_writer.cpp
    frame_schedule.cpp
    image.cpp
    offscreen_renderer.cpp
    osmesa_api.cpp
    png_writer.cpp
    primitive_meshes.cpp
    render_options.cpp
    robot_scene.cpp
    scene_validation.cpp
    video_writer.cpp
    walk_frame.cpp
    walk_video.cpp
    yuv420.cpp
  PUBLIC naowalk_common naowalk_model Threads::Threads
  PRIVATE PkgConfig::libpng ${CMAKE_DL_LIBS})
target_include_directories(naowalk_render PRIVATE ${osmesa_INCLUDE_DIRS})
target_compile_definitions(naowalk_render PRIVATE NAOWALK_OSMESA_LIBRARY="${osmesa_soname}")
