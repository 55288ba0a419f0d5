# host_sim: the simulated robots, their controllers, the collisions and the scenes that run
# the firmware detector. One folder per room; each has its own CMakeLists.txt.
add_subdirectory(plant)
add_subdirectory(motion)
add_subdirectory(contact)
