# Generators for files kept in the repository.
add_executable(make_textures make_textures.cpp)
target_link_libraries(make_textures PRIVATE hopsim_render)
