# A best compromise of the multi-start fit with the Fig. 12 trends in the
# objective (weight 10), kept to document the conflict (README.md,
# "Reproduction of the paper"); not a reference vehicle. Started from the
# first refit with the swingarm pitch inertia at 2.7 kg m^2 and the saddle at
# x = 0.80 m (all four trends hold there, 15 other targets fail); seed 4, 6
# starts of 2500 evaluations (normal perturbations of 0.2), the best polished
# with 8000 (23001 evaluations, before the trim-travel terms were in the
# objective). Measure it: build/tests/fit/fit_scooter check THIS_FILE . --trends=----
extends: ../../vehicles/scooter150-refit1.yaml
geometry:
  caster_angle: 0.45209232172668384
  fork_offset: 0.039803462568045574
  swingarm_pivot: [0.42493067776108534, 0.34614865536411304]
bodies:
  frame:
    mass: 60.029586211599252
    center_of_mass: [0.54855804986291767, 0.74690459407595422]
    pitch_inertia: 16.825406226893662
  rider:
    center_of_mass: [0.67972349944441313, 0.90772651617948352]
    pitch_inertia: 8.2003957211700698
  swingarm:
    mass: 31.831489667500676
    center_of_mass: [0.13659646837814979, 0.32710337826782476]
    pitch_inertia: 0.30100652431540698
  fork:
    mass: 2.9934643639133638
wheels:
  front:
    mass: 6.7470103954616256
  rear:
    mass: 10.566496506938392
suspension:
  front:
    preload: 69.436653732811592
  rear:
    preload: 0.0017104664358558175
    upper_mount: [-0.17901428857229595, 0.47682839258595228]
    lower_mount: [-0.14731854657795618, 0.16766118570835692]
    damper_upper_mount: [0.046704104886492792, 0.6983557149088957]
    damper_lower_mount: [-0.076510964656731836, 0.26452937156026429]
tyres:
  front:
    radial_stiffness: 100255.28701679625
    radial_damping: 229.55126252328733
  rear:
    radial_stiffness: 91926.423336368563
    radial_damping: 0.0077767175088894192
comfort_points:
  saddle:
    position: [0.78330355341984259, 0.67413785234442147]
