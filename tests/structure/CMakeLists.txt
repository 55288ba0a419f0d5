# The house's structure, from its own includes and link lines (issue 31; docs/layout.md):
# project headers included as tauguard/<path>, folders on floors with no include running up,
# and the FRI shim (a Linux program beside the robot) free of the computer algebra system and
# of urdfdom. Each check shown to fail on an input made to fail it.
set(floors firmware,formats,codegen,hal,toolchain,host_sim,calibration,identification,apps)
add_test(NAME structure_includes_run_down_the_floors
         COMMAND ${TAUGUARD_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR} --floors ${floors})
add_test(NAME structure_check_refuses_an_upward_include
         COMMAND ${TAUGUARD_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/fixture_upward --floors low,high)
set_tests_properties(structure_check_refuses_an_upward_include PROPERTIES
                     PASS_REGULAR_EXPRESSION "low/ includes high/, a floor above it.*\n.*included as tauguard/<path from the root>")
if(TARGET tauguard-fri-shim)
  add_test(NAME fri_shim_links_no_cas_or_urdf
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/links_without.sh ${CMAKE_BINARY_DIR}/build.ninja
                   $<TARGET_FILE:tauguard-fri-shim> "ginac|urdf|cln|tauguard_codegen")
  # ... and the check sees them where they are: the generator links both.
  add_test(NAME links_check_sees_the_cas_in_the_generator
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/links_without.sh ${CMAKE_BINARY_DIR}/build.ninja
                   $<TARGET_FILE:tauguard-gen> "ginac|urdf")
  set_tests_properties(links_check_sees_the_cas_in_the_generator PROPERTIES WILL_FAIL TRUE)
endif()

# Every docs page, section and repository path the project names exists; and the check
# finds a missing page, a missing section and a missing path in a fixture made of them.
add_test(NAME docs_references_resolve
         COMMAND ${TAUGUARD_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py ${PROJECT_SOURCE_DIR})
add_test(NAME docs_check_finds_broken_references
         COMMAND ${TAUGUARD_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py ${CMAKE_CURRENT_SOURCE_DIR}/fixture_docs)
set_tests_properties(docs_check_finds_broken_references PROPERTIES
                     PASS_REGULAR_EXPRESSION "docs/missing.md does not exist.*\n.*has no section \"No such section\".*\n.*firmware/no_such_file.hpp does not exist")
