# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer harnesses, one per loader. The normal suite runs each one (through
# driver.c, without libFuzzer) over its seed corpus and tests/fuzz/regressions/<name>/,
# where every input a campaign found to crash, time out or exhaust memory is kept.
# With -Dfuzz=true (clang) each is also built as a libFuzzer executable fuzz_<name>.
src = meson.project_source_root()
fuzz_seeds = {
  'vehicle' : [src / 'vehicles', src / 'tests/data', src / 'tests/data/bad'],
  'mission' : [src / 'vehicles/missions', src / 'tests/data/missions', src / 'tests/data/bad-missions'],
  'speed_log' : [src / 'tests/data/missions', src / 'tests/data/bad-missions'],
  'template' : [src / 'templates', src / 'tests/data/bad-templates'],
  'thresholds' : [src / 'vehicles/thresholds.yaml', src / 'tests/data/bad-thresholds'],
  'rig' : [src / 'tests/data/rig', src / 'tests/data/bad-rig'],
  # seeds/uff: binary 58b copies of tests/data/rig's single-even (little endian),
  # double-uneven (big endian, double) and velocity-coherence (little endian),
  # written by binary58() of tests/rig/check_uff58b.py
  'uff' : [src / 'tests/data/rig', src / 'tests/data/bad-rig', src / 'tests/fuzz/seeds/uff'],
}
# the rig harness links the measurement files its seed descriptions name
fuzz_args = {
  'rig' : ['-DRC_FUZZ_RIG_DATA="' + src / 'tests/data/rig' + ':' + src / 'tests/data/bad-rig' + '"'],
}
fuzz_exes = {}
foreach name, seeds : fuzz_seeds
  harness = files('fuzz_' + name + '.c')
  args = fuzz_args.get(name, [])
  regress = executable('fuzz_regress_' + name, harness, 'driver.c', c_args : args,
    dependencies : [ridecomfort_dep], include_directories : pub_inc)
  test('fuzz-' + name, regress, args : seeds + [meson.current_source_dir() / 'regressions' / name],
    suite : 'fuzz-regressions', timeout : 120)
  if get_option('fuzz')
    fuzz_exes += { name : executable('fuzz_' + name, harness,
      c_args : args + ['-fsanitize=fuzzer'], link_args : ['-fsanitize=fuzzer'],
      dependencies : [ridecomfort_dep], include_directories : pub_inc) }
  endif
endforeach
