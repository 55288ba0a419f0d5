# A second robot named 'puma560' (tests/robots/name_clash/CMakeLists.txt).
format: tauguard-detector-1
base: ../../../robots/puma560_detector.yaml
robot: puma560
