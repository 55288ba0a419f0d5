# The installable package (docs/package.md): `cmake --install <build> --prefix <P>` puts the
# firmware's sources and the generator under <P>, and a project of one's own finds them with
# find_package(tauguard CONFIG) (CMAKE_PREFIX_PATH=<P>):
#
#   tauguard::fixed       the fixed-point runtime (header-only, integer-only: firmware/fixed/)
#   tauguard::detector    the header-only detector (firmware/detector/, the shipped filters)
#   tauguard::can         the CAN joint-module codec and cycle receiver (hal/can/), compiled
#                         by the consumer with its own toolchain (sources, not a library)
#   tauguard::board_mps2  the QEMU mps2 boards' startup code, UART, timer and semihosting
#                         (sources, for images: tauguard_mps2_image)
#   tauguard::tauguard-gen the generator, an imported executable of the host
#   tauguard_add_robot()  a robot of one's own from its detector file (TauguardRobots.cmake)
#   tauguard_mps2_image() an image of a toolchain file's board (TauguardImage.cmake)
#   <P>/share/tauguard/toolchain/cortex-m{3,4f,7}.cmake  the toolchain files
#
# Sources the consumer compiles go to <P>/share/tauguard/src/<their path here>, headers to
# <P>/include/tauguard/<their path here>: the includes stay those of the repository
# ("tauguard/hal/can/protocol.hpp"; "detector/arith.hpp" inside firmware/).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(pkg_cmake ${CMAKE_INSTALL_DATADIR}/tauguard/cmake)
set(pkg_src ${CMAKE_INSTALL_DATADIR}/tauguard/src)
set(pkg_include ${CMAKE_INSTALL_INCLUDEDIR}/tauguard)
set(root ${PROJECT_SOURCE_DIR})

# Headers.
install(DIRECTORY ${root}/firmware/detector ${root}/firmware/fixed DESTINATION ${pkg_include}/firmware
        FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY ${root}/firmware/generated/filters DESTINATION ${pkg_include}/firmware/generated
        FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY ${root}/hal/interfaces ${root}/hal/can ${root}/hal/mps2 ${root}/hal/semihosting
        DESTINATION ${pkg_include}/hal FILES_MATCHING PATTERN "*.hpp")
install(FILES ${root}/toolchain/mcu/startup/startup.hpp DESTINATION ${pkg_include}/toolchain/mcu/startup)

# Sources the consumer compiles: the CAN codec (the same list the MCU check builds) and the board.
include(${root}/toolchain/cmake/TauguardImage.cmake)
set(can_sources)
foreach(file IN LISTS TAUGUARD_CAN_MCU_SOURCES)
  file(RELATIVE_PATH relative ${root} ${file})
  list(APPEND can_sources ${relative})
endforeach()
foreach(relative IN LISTS can_sources TAUGUARD_MPS2_BOARD_SOURCES)
  get_filename_component(dir ${relative} DIRECTORY)
  install(FILES ${root}/${relative} DESTINATION ${pkg_src}/${dir})
endforeach()
install(DIRECTORY ${root}/toolchain/mcu/linker DESTINATION ${CMAKE_INSTALL_DATADIR}/tauguard/mcu)
install(FILES ${root}/toolchain/mcu/check_image.cmake DESTINATION ${CMAKE_INSTALL_DATADIR}/tauguard/mcu)
install(FILES ${root}/toolchain/cmake/arm-none-eabi-gcc.cmake ${root}/toolchain/cmake/cortex-m3.cmake
              ${root}/toolchain/cmake/cortex-m4f.cmake ${root}/toolchain/cmake/cortex-m7.cmake
        DESTINATION ${CMAKE_INSTALL_DATADIR}/tauguard/toolchain)

# The exported targets: interface libraries whose paths exist only once installed.
add_library(tauguard_package_fixed INTERFACE)
target_include_directories(tauguard_package_fixed INTERFACE $<INSTALL_INTERFACE:${pkg_include}/firmware>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(tauguard_package_fixed INTERFACE cxx_std_20)
add_library(tauguard_package_detector INTERFACE)
target_include_directories(tauguard_package_detector INTERFACE $<INSTALL_INTERFACE:${pkg_include}/firmware/generated>)
target_link_libraries(tauguard_package_detector INTERFACE tauguard_package_fixed)
add_library(tauguard_package_can INTERFACE)
list(TRANSFORM can_sources PREPEND "$<INSTALL_PREFIX>/${pkg_src}/" OUTPUT_VARIABLE can_installed)
target_sources(tauguard_package_can INTERFACE $<INSTALL_INTERFACE:${can_installed}>)
target_link_libraries(tauguard_package_can INTERFACE tauguard_package_fixed)
add_library(tauguard_package_board_mps2 INTERFACE)
list(TRANSFORM TAUGUARD_MPS2_BOARD_SOURCES PREPEND "$<INSTALL_PREFIX>/${pkg_src}/" OUTPUT_VARIABLE board_installed)
target_sources(tauguard_package_board_mps2 INTERFACE $<INSTALL_INTERFACE:${board_installed}>)
target_link_libraries(tauguard_package_board_mps2 INTERFACE tauguard_package_fixed)
foreach(t fixed detector can board_mps2)
  set_target_properties(tauguard_package_${t} PROPERTIES EXPORT_NAME ${t})
endforeach()
install(TARGETS tauguard_package_fixed tauguard_package_detector tauguard_package_can tauguard_package_board_mps2
                tauguard-gen
        EXPORT tauguardTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT tauguardTargets NAMESPACE tauguard:: DESTINATION ${pkg_cmake})

configure_package_config_file(tauguardConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/tauguardConfig.cmake
                              INSTALL_DESTINATION ${pkg_cmake} PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/tauguardConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)  # headers, sources, a host tool
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tauguardConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/tauguardConfigVersion.cmake
              ${root}/toolchain/cmake/TauguardRobots.cmake ${root}/toolchain/cmake/TauguardImage.cmake
        DESTINATION ${pkg_cmake})
