# Suites of host_sim/, one file per room.
include(${CMAKE_CURRENT_SOURCE_DIR}/plant.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/motion.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/contact.cmake)
if(TARGET tauguard_sim_scene)
  include(${CMAKE_CURRENT_SOURCE_DIR}/scene.cmake)
endif()
