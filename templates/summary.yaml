# SPDX-License-Identifier: GPL-3.0-or-later
# Two-page summary: the index table and the three most telling figures.
title: Ride comfort summary
paper: A4
missions:
  - ../vehicles/missions/mean-speed.yaml
  - ../vehicles/missions/main-road.yaml
  - ../vehicles/missions/urban.yaml
sections:
  - type: indices
    title: Comfort indices of {vehicle}
    caption: Missions and comfort indices.
  - type: figure
    figure: mission_comparison
    caption: Mean PSD of the saddle accelerations for the missions {missions}.
  - type: figure
    figure: weighted_psd
    caption: Mean PSD over the {mission} mission, without and with ISO 2631-1 weighting.
    missions: [main-road]
  - type: figure
    figure: correlated_frf
    caption: Correlated FRFs at {speeds} m/s.
    speeds: [5, 20, 35]
