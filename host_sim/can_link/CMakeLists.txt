# The scene's sensor data over the CAN joint-module protocol (docs/can-protocol.md): the
# emulated modules, the faulty gateway and the co-processor's joint bus (can_sensor_link.hpp,
# header-only: it is a template on the detector's arithmetic and joint count), and the
# fault-injection schedule with its per-cycle checks (fault_campaign.*).
add_library(tauguard_sim_can_link STATIC fault_campaign.cpp)
target_link_libraries(tauguard_sim_can_link PUBLIC tauguard_include_root)
target_link_libraries(tauguard_sim_can_link PUBLIC tauguard_inprocess_can tauguard_can_emulator tauguard_can_detector
                      tauguard_sim_plant)
