# The detector for the LWR IV+ with its identified model (robot 'lwr4_identified',
# docs/identification.md): the LWR's own parameters (lwr4_detector.yaml) over the model of
# robots/lwr4.yaml with the base parameters of tauguard-identify's fit. The fit used the
# torque sensors, whose friction is link side, so the generator keeps the description's
# motor friction, and the defaults read it from there as for 'lwr4'.
format: tauguard-detector-1
base: lwr4_detector.yaml
robot: lwr4_identified
identified_parameters: identified/lwr4_identified.yaml
