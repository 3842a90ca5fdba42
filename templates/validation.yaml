# SPDX-License-Identifier: GPL-3.0-or-later
# Validation of the linear method against the time-domain simulation of the
# non-linear model (paper section 4.5, Fig. 11). Not part of the default
# design-review template: the two 60 s simulations add about 2 s of CPU.
title: Validation of the linear ride-comfort method
paper: A4
missions:
  - ../vehicles/missions/mean-speed.yaml
sections:
  - type: title
  - type: contents
    title: Contents
  - type: indices
    title: Comfort indices (frequency domain)
    text: >-
      The frequency-domain indices of the paper's method. A dagger marks a mission whose linear
      assumptions fail one of the checks listed under the table.
    caption: Missions and comfort indices.
  - type: adhesion
    title: Tyre load variation (frequency domain)
    caption: Tyre load variation.
  - type: time_domain
    title: Time-domain simulation of the non-linear model
    text: >-
      The full non-linear model integrated in time (GSL rkf45) over a road synthesised with the
      mission's road PSD (both wheels on one profile), at a speed that sweeps the mission's density
      through the drive torque. The same mission on the paper's very good and average roads.
    missions: [mean-speed]
    new_page: true
