# formats/: the shared file formats, each read and written in one place.
tauguard_test(test_formats_files test_formats_files.cpp)
target_link_libraries(test_formats_files PRIVATE tauguard_trajectory tauguard_robot_urdf)
tauguard_test(test_yaml_field test_yaml_field.cpp)
target_link_libraries(test_yaml_field PRIVATE tauguard_formats_common)
tauguard_test(test_detector_file test_detector_file.cpp)
target_link_libraries(test_detector_file PRIVATE tauguard_detector_file)
