# A best compromise of the multi-start fit with the Fig. 12 trends in the
# objective (weight 10), kept to document the conflict (README.md,
# "Reproduction of the paper"); not a reference vehicle. Written by (in
# tests/fit; 20001 + 6000 evaluations, before the trim-travel terms were in
# the objective):
#   ../../build/tests/fit/fit_scooter search ../../vehicles/scooter150-refit1.yaml ../.. 3 8 2500 6000 10 0.5 OUT.yaml
# Measure it: build/tests/fit/fit_scooter check THIS_FILE . --trends=----
extends: ../../vehicles/scooter150-refit1.yaml
geometry:
  caster_angle: 0.40228235048624383
  fork_offset: 0.059978216667686962
  swingarm_pivot: [0.36558312791581987, 0.30060392418739018]
bodies:
  frame:
    mass: 61.639390166368877
    center_of_mass: [0.50241762978961901, 0.74575026787784993]
    pitch_inertia: 13.312891395462302
  rider:
    center_of_mass: [0.68532062640726632, 0.90966624625659509]
    pitch_inertia: 9.954418940347086
  swingarm:
    mass: 31.87967501396199
    center_of_mass: [0.12384709922480641, 0.306444365030074]
    pitch_inertia: 0.30203258398476979
  fork:
    mass: 3.5721772907702358
wheels:
  front:
    mass: 6.6525199150139764
  rear:
    mass: 10.590084869816781
suspension:
  front:
    preload: 236.294744064583
  rear:
    preload: 2.634778234777857
    upper_mount: [-0.19465975456461532, 0.45122498277827694]
    lower_mount: [-0.14952364894526565, 0.15043242898876935]
    damper_upper_mount: [0.13781885923909737, 0.71425080691427312]
    damper_lower_mount: [-0.068123031398900191, 0.38943843466678829]
tyres:
  front:
    radial_stiffness: 101325.3769736454
    radial_damping: 257.27447840992522
  rear:
    radial_stiffness: 95627.56850191101
    radial_damping: 0.012716378335331235
comfort_points:
  saddle:
    position: [0.76831293356146735, 0.67040797607824687]
