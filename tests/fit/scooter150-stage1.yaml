# Stage 1 of the reproducible fit of vehicles/scooter150.yaml (issue 10),
# written by (in tests/fit; 14002 evaluations, about 1.5 min of CPU):
#   ../../build/tests/fit/fit_scooter search ../../vehicles/scooter150-refit1.yaml ../.. 1 4 2000 6000 0 0.3 scooter150-stage1.yaml
# (seed 1; 4 starts of 2000 evaluations: the first refit, then 3 normal
# perturbations of 0.3 in the fit's unbounded variable; the best, start 0,
# polished with 6000; the Fig. 12 trends left out of the objective). Stage 2
# and the test that reruns it: tests/fit/meson.build (fit-reproduce).
extends: ../../vehicles/scooter150-refit1.yaml
geometry:
  caster_angle: 0.51998309101158868
  fork_offset: 0.020005077437811207
  swingarm_pivot: [0.2515251432480457, 0.34173434831870736]
bodies:
  frame:
    mass: 69.919747148986474
    center_of_mass: [0.60499939390668189, 0.74460380285145766]
    pitch_inertia: 16.010257145803159
  rider:
    center_of_mass: [0.55123280231435134, 0.92147644452670896]
    pitch_inertia: 8.0413388846832525
  swingarm:
    mass: 31.992990209150577
    center_of_mass: [0.074377700265163188, 0.34991412366397823]
    pitch_inertia: 0.30000040217988866
  fork:
    mass: 3.6870170556374684
wheels:
  front:
    mass: 7.6172065790975747
  rear:
    mass: 7.0011058198018326
suspension:
  front:
    preload: 217.81810531678224
  rear:
    preload: 13.813936918515369
    upper_mount: [-0.29804177592782322, 0.45051524119701303]
    lower_mount: [-0.14983223056604467, 0.18017596702012659]
    damper_upper_mount: [-0.042641676677871221, 0.76944872612849247]
    damper_lower_mount: [-0.052707388474693029, 0.3491105293458413]
tyres:
  front:
    radial_stiffness: 126154.65319536018
    radial_damping: 272.05865670370241
  rear:
    radial_stiffness: 91746.698902715812
    radial_damping: 1.7331113441473811
comfort_points:
  saddle:
    position: [0.56258390357576671, 0.67971690800017037]
