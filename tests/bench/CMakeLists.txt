# Benchmarks: plain executables, not registered with ctest. Each block stands alone.

# render (issue 7): frames per second of the humanoid scene and ffmpeg encode time.
if(TARGET naowalk_render)
  add_executable(render_bench render_bench.cpp)
  target_compile_options(render_bench PRIVATE ${NAOWALK_WARNINGS})
  target_include_directories(render_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests/render)
  target_link_libraries(render_bench PRIVATE naowalk_render)
endif()
