# Limits a design variant must meet against its base, for
#   ridecomfort compare BASE.yaml VARIANT.yaml --thresholds vehicles/thresholds.yaml -o DIR
# (schema in vehicles/README.md). Every key names a result; each limit is
# checked for every mission, unless a mission sets its own under `missions:`.
I0: {max_increase_percent: 2}          # comfort may not get worse by more than 2 %
Q0: {max_increase_percent: 5}
adhesion_index.front: {max: 0.65}      # rms dynamic over static tyre load (reference scooter: 0.43-0.60)
adhesion_index.rear: {max: 0.45}
modes.bounce.damping_ratio: {min: 0.25}
modes.pitch.damping_ratio: {min: 0.25}
modes.bounce.frequency_hz: {min: 1.0, max: 3.5}
static_sag.front: {max: 0.045}         # m, of the fork's travel at rest
missions:
  urban:
    I0: {max_increase_percent: 1}      # the city mission is the sales argument
