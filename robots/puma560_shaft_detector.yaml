# The detector for the PUMA 560 holding the shaft (robot 'puma560_shaft',
# robots/puma560_shaft.yaml): the thesis's section 5.4.2 uses "the same values of gamma,
# eps_fr and alpha as given in Table 5.3", so these are the PUMA's own parameters
# (puma560_detector.yaml) over the shaft's model; friction and limits come from the shaft's
# description, which differs from the PUMA's in link 6's inertia only.
format: tauguard-detector-1
base: puma560_detector.yaml
robot: puma560_shaft
description: puma560_shaft.yaml
model_band: puma560_shaft_model_band.yaml
