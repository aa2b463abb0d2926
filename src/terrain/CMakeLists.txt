# The ground beyond the flat plane: terrain files and their height grids (no ODE).
hopsim_library(hopsim_terrain SOURCES terrain.cpp terrain_file.cpp LINK hopsim_io)
