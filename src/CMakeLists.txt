# One target per folder, linked by name. dem and lbm never see each other; coupling sees both.
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(lbm)
add_subdirectory(geometry)
add_subdirectory(dem)
add_subdirectory(scene)
add_subdirectory(coupling)
add_subdirectory(app)
