# SPDX-License-Identifier: GPL-3.0-or-later
# Default design-review report: every figure and table of the method.
# Placeholders: {vehicle} {speed} {speeds} {missions} {mission} {frequency}
# {date} {tool} {road}. Mission paths are relative to this file.
title: Ride comfort design review
paper: A4
missions:
  - ../vehicles/missions/uniform.yaml
  - ../vehicles/missions/mean-speed.yaml
  - ../vehicles/missions/main-road.yaml
  - ../vehicles/missions/urban.yaml
frf_speed: 20
sections:
  - type: title
  - type: contents
    title: Contents
  - type: vehicle
    title: Vehicle data and trim
    text: >-
      The vehicle as described in its input file, and its trim (steady
      straight running) at {speeds} m/s on a level road.
    speeds: [5, 20, 35]
  - type: modes
    title: Modal analysis
    text: >-
      Modes of the linearised vehicle at {speed} m/s, from the eigenvalues of
      the first-order form; modes are named from their kinetic energy.
    caption: Modal characteristics of {vehicle} at {speed} m/s (layout of the paper's Table 1).
  - type: figure
    figure: frf
    title: Frequency response functions
    caption: >-
      Saddle accelerations per unit road displacement under the front (f) and
      rear (r) wheel at {speed} m/s, magnitude and phase; dashed lines mark the
      natural frequencies of the modes (the paper's Fig. 2).
    frequency: [0, 20]
  - type: figure
    figure: nyquist
    title: Wheelbase filtering
    caption: >-
      Nyquist plots of the vertical saddle FRFs: a) front and rear input with
      their vectors at {frequency} Hz; b) the correlated FRF at {speed} m/s,
      the rear vector rotated by the wheelbase delay (the paper's Fig. 3).
    nyquist_frequency: 13.2
    speed: 20
  - type: figure
    figure: correlated_frf
    title: Correlated FRFs
    caption: Magnitude of the correlated (wheelbase-filtered) FRFs at {speeds} m/s (the paper's Fig. 4).
    speeds: [5, 20, 35]
  - type: figure
    figure: road_psd
    title: Road and acceleration spectra
    caption: PSD of the road profile ({road}) at {speeds} m/s (the paper's Fig. 5).
    speeds: [5, 20, 35]
    frequency: [0.1, 20]
  - type: figure
    figure: acceleration_psd
    caption: PSD of the saddle accelerations at {speeds} m/s on the {road} road (the paper's Fig. 6).
    speeds: [5, 20, 35]
  - type: figure
    figure: mission_psd
    title: Mission averages
    caption: >-
      Mean PSD of the saddle accelerations over the {mission} mission, and the
      limit curves without wheelbase filtering (eq. 29; the paper's Fig. 7).
    missions: [uniform]
  - type: figure
    figure: speed_density
    caption: Speed probability densities of the missions {missions} (the paper's Fig. 8).
  - type: figure
    figure: mission_comparison
    caption: Mean PSD of the saddle accelerations for the missions {missions} (the paper's Fig. 9).
    missions: [mean-speed, main-road, urban]
  - type: figure
    figure: weighted_psd
    caption: >-
      Mean PSD of the saddle accelerations over the {mission} mission, without
      and with the ISO 2631-1 frequency weighting (the paper's Fig. 10).
    missions: [mean-speed]
  - type: indices
    title: Comfort indices
    text: >-
      The indices of each mission (eq. 30-33 of the paper), with the
      ISO 2631-1 comfort reaction to the weighted rms acceleration I.
    caption: Missions and comfort indices (layout of the paper's Table 3).
  - type: adhesion
    title: Tyre load variation
    text: >-
      The rms of the dynamic radial load of each tyre over the mission (0-20 Hz),
      relative to its static load: values approaching 1 mean the tyre is often
      close to losing contact, beyond the validity of the linear model.
    caption: Adhesion indices.
  - type: figure
    figure: sensitivity
    title: Sensitivity to the suspension settings
    caption: >-
      Comfort index I<sub>0</sub> of the {mission} mission against a) front and
      rear damping, b) front and rear stiffness, the other two at their
      reference values (the paper's Fig. 12).
    missions: [main-road]
    grid: 11
  - type: animations
    title: Mode shapes
    text: >-
      Phases of one cycle of each mode at {speed} m/s, motion magnified for
      visibility (the scale is printed on each frame); the looping animations
      are beside this report in <tt>modes/</tt>.
    caption: Mode shape
    new_page: true
  - type: method
    title: Method and conventions
