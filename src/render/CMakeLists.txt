# Scene -> pixels -> PNG/MP4, off-screen through OSMesa. Knows nothing of ODE.
hopsim_library(hopsim_render SOURCES offscreen_context.cpp camera.cpp shape_mesh.cpp sky_and_ground.cpp
  terrain_mesh.cpp textures.cpp renderer.cpp png_image.cpp png_encoder.cpp frame_writer.cpp frame_recorder.cpp
  LINK hopsim_io PkgConfig::OSMESA PkgConfig::LIBDEFLATE PNG::PNG Threads::Threads)
