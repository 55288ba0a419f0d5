# host_sim: the simulated robots, their controllers, the collisions and the scenes that run
# the firmware detector. One folder per room; each has its own CMakeLists.txt.
add_subdirectory(plant)
add_subdirectory(motion)
add_subdirectory(contact)
if(TARGET tauguard_fri)
  add_subdirectory(fri_krc)  # the fake KRC for the FRI shim (hal/fri/)
endif()
if(TARGET tauguard_models_fixed)
  add_subdirectory(can_link)  # the sensor data over the CAN joint-module protocol
  # Scenes run the detector, which needs the generated models of firmware/generated/.
  add_subdirectory(scene)
endif()
