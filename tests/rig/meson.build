# SPDX-License-Identifier: GPL-3.0-or-later
# The synthetic rig test generator (UFF 58 with noise and coherence) behind
# the measured-FRF tests and the shipped example in vehicles/rig/.
rig_synth = executable('rig_synth', 'rig_synth.c',
  dependencies : [ridecomfort_dep, gsl_dep],
  include_directories : pub_inc)

rig_dump = executable('rig_dump', 'rig_dump.c',
  dependencies : [ridecomfort_dep],
  include_directories : pub_inc)
test('rig-measured', find_program('python3'),
  args : [files('check_rig.py'), ridecomfort_exe, rig_synth, meson.project_source_root(), rig_dump],
  suite : 'cli', timeout : 300)

# Binary UFF 58b: the hand-written ASCII files rewritten as 58b must read the
# same; malformed binary files refused with their line and column.
test('rig-uff58b', find_program('python3'),
  args : [files('check_uff58b.py'), ridecomfort_exe, rig_dump, rig_synth, meson.project_source_root()],
  suite : 'cli', timeout : 300)
