# Finds the host dependencies of tauguard. Each one is a Debian 12 package; when one is
# missing, the message names the package that provides it, and toolchain/install-deps.sh
# installs them all.

function(tauguard_missing what package)
  message(FATAL_ERROR
    "tauguard: ${what} not found. It comes from the Debian 12 package '${package}': "
    "run 'bash toolchain/install-deps.sh' (or 'apt-get install ${package}').")
endfunction()

find_package(PkgConfig QUIET)
if(NOT PKG_CONFIG_FOUND)
  tauguard_missing("pkg-config" "pkg-config")
endif()

find_package(Eigen3 3.4 QUIET NO_MODULE)
if(NOT Eigen3_FOUND)
  tauguard_missing("Eigen 3.4" "libeigen3-dev")
endif()

pkg_check_modules(GINAC QUIET IMPORTED_TARGET ginac>=1.8)
if(NOT GINAC_FOUND)
  tauguard_missing("GiNaC >= 1.8" "libginac-dev")
endif()

find_package(yaml-cpp 0.7 QUIET)
if(NOT yaml-cpp_FOUND)
  tauguard_missing("yaml-cpp 0.7" "libyaml-cpp-dev")
endif()

# CLI11: every program's command line (apps/common/command_line.hpp); header-only.
find_package(CLI11 2.1 QUIET CONFIG)
if(NOT CLI11_FOUND OR NOT TARGET CLI11::CLI11)
  tauguard_missing("CLI11 2.1" "libcli11-dev")
endif()

pkg_check_modules(URDFDOM QUIET IMPORTED_TARGET urdfdom)
if(NOT URDFDOM_FOUND)
  tauguard_missing("urdfdom" "liburdfdom-dev")
endif()

# NLopt: the C library's CMake package, and the C++ header nlopt.hpp (an inline wrapper
# of the C API) from libnlopt-cxx-dev, which depends on libnlopt-dev.
find_package(NLopt 2.7 QUIET CONFIG)
find_file(TAUGUARD_NLOPT_HPP nlopt.hpp)
if(NOT NLopt_FOUND OR NOT TARGET NLopt::nlopt OR NOT TAUGUARD_NLOPT_HPP)
  tauguard_missing("NLopt 2.7 with its C++ header nlopt.hpp" "libnlopt-cxx-dev")
endif()

pkg_check_modules(OROCOS_KDL QUIET IMPORTED_TARGET orocos-kdl>=1.5)
if(NOT OROCOS_KDL_FOUND)
  tauguard_missing("orocos KDL >= 1.5" "liborocos-kdl-dev")
endif()

pkg_check_modules(LIBCRYPTO QUIET IMPORTED_TARGET libcrypto>=3.0)
if(NOT LIBCRYPTO_FOUND)
  tauguard_missing("OpenSSL's libcrypto >= 3.0 (SHA-256 of calibration logs)" "libssl-dev")
endif()

find_package(GTest 1.12 QUIET)
if(NOT GTest_FOUND)
  tauguard_missing("GoogleTest" "libgtest-dev")
endif()

find_package(benchmark 1.7 QUIET)
if(NOT benchmark_FOUND)
  tauguard_missing("Google Benchmark" "libbenchmark-dev")
endif()
