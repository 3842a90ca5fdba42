# SPDX-License-Identifier: GPL-3.0-or-later
test_args = ['-DRC_SOURCE_DIR="' + meson.project_source_root() + '"']

# `meson test -C build --setup valgrind` runs every C test program under
# memcheck, and every `ridecomfort` the shell drivers start (valgrind-wrap.sh)
valgrind = find_program('valgrind', required : false)
if valgrind.found()
  # animations of 8 frames a loop (RC_TEST_FRAMES, honoured by cli.sh): a report's
  # 4 x 48 llvmpipe frames take most of an hour under memcheck; report-missions
  # renders each shipped mission alone, all together and the user-written one
  # instead of every subset (RC_TEST_MISSION_SUBSETS, report_missions.py); the
  # unit test simulate cuts its rides to 16 s of record (RC_TEST_SIM_SECONDS,
  # test_simulate.c: 46 s of integration are about an hour under memcheck) and
  # does not apply the checks of statistics tuned for the long records
  add_test_setup('valgrind', exe_wrapper : [find_program('valgrind-wrap.sh')], timeout_multiplier : 30,
    env : {'RC_TEST_FRAMES' : '8', 'RC_TEST_MISSION_SUBSETS' : 'few', 'RC_TEST_SIM_SECONDS' : '16'})
endif

foreach t : ['study', 'model', 'modes', 'config', 'mutations', 'weighting', 'road', 'frf', 'mission', 'analysis', 'plot', 'anim', 'forced', 'rig', 'ride', 'simulate']
  exe = executable('test_' + t, 'test_' + t + '.c',
    c_args : test_args,
    # the plotting module is private to src/output: linked from its static library
    link_with : t == 'plot' ? [output_lib] : [],
    dependencies : [ridecomfort_dep, fftw_dep, cairo_dep, pangocairo_dep, gif_dep],
    include_directories : t == 'plot' ? [pub_inc, output_inc] : [pub_inc])
  test(t, exe, suite : 'unit', timeout : 120)
endforeach

# tests of code private to the model's static library, linked here: the FRF
# grid's code paths (portable, AVX2 + FMA, AVX-512) bit for bit; the
# interleaved eigen-decompositions and FRF set-up give one problem's bits
foreach t : [['frf-paths', 'test_frf_paths'], ['eigen-batch', 'test_eigen_batch']]
  exe = executable(t[1], t[1] + '.c',
    c_args : test_args,
    link_with : [model_lib],
    dependencies : [ridecomfort_dep, m_dep, lapacke_dep, openblas_dep, gsl_dep, fftw_dep],
    include_directories : [pub_inc, include_directories('../src/model')])
  test(t[0], exe, suite : 'unit', timeout : 120)
endforeach

test('cli', find_program('sh'), args : [files('cli.sh'), ridecomfort_exe, meson.project_source_root()],
  suite : 'cli', timeout : 600)
# implausible speeds and frequencies: options and files, exit 2, file:line:col
test('plausibility', find_program('sh'), args : [files('plausibility.sh'), ridecomfort_exe, meson.project_source_root()],
  suite : 'cli', timeout : 300)
# trim failures: what was found, the key at file:line:col, the likely cause
test('trim-hint', find_program('sh'), args : [files('trim_hint.sh'), ridecomfort_exe, meson.project_source_root()],
  suite : 'cli', timeout : 300)
# all-or-nothing output: kill -9 at 12 points of a report, SIGTERM, the lock,
# a full tmpfs (skipped without mount permission), a foreign directory
test('outdir', find_program('sh'), args : [files('outdir.sh'), ridecomfort_exe, meson.project_source_root(), '12'],
  suite : 'cli', timeout : 600)
# the same for fit (kill -9 at 8 points, the lock held by flock(1), a full tmpfs)
test('outdir-fit', find_program('sh'), args : [files('outdir.sh'), ridecomfort_exe, meson.project_source_root(), '8', 'fit'],
  suite : 'cli', timeout : 600)
# allocation-failure sweeps (a -Dalloc_fail=true build, tests/alloc/alloc_fail.sh):
# analyze, every one of its allocations (8 of them also under memcheck);
# report, every 250th and every one inside the template loader; analyze --frf
# (rig schema, UFF 58), every one (6 under memcheck); compare, every 25th and
# every one of its loaders (vehicle and variant, flattening, mission,
# thresholds; 6 under memcheck); animate, every 5th and every one of the
# renderer's set-up and the forced response; analyze of a speed-log mission,
# every one of the mission loader (and its CSV); analyze --frf of a rig test
# in CSV, every one; a 2 x 2 sweep, every one (out of memory in the engine is
# the run's error, not a failed design); optimize, every 61st. .ci/run's alloc step: about 4 CPU-minutes in all
if get_option('alloc_fail')
  alloc_sh = files('alloc/alloc_fail.sh')
  alloc_root = meson.project_source_root()
  test('alloc-fail-analyze', find_program('sh'), args : [alloc_sh, allocfail_exe, alloc_root, 'analyze'],
    env : ['LEAKS=8'], suite : 'alloc-fail', timeout : 1200)
  test('alloc-fail-report', find_program('sh'), args : [alloc_sh, allocfail_exe, alloc_root, 'report', '1', '250'],
    env : ['LOADERS=rc_config_load_template'], suite : 'alloc-fail', timeout : 1200)
  test('alloc-fail-frf', find_program('sh'), args : [alloc_sh, allocfail_exe, alloc_root, 'frf'],
    env : ['LEAKS=6'], suite : 'alloc-fail', timeout : 1200)
  test('alloc-fail-compare', find_program('sh'), args : [alloc_sh, allocfail_exe, alloc_root, 'compare', '1', '25'],
    env : ['LOADERS=rc_config_load_vehicle,rc_config_flatten,rc_config_load_mission,rc_config_load_thresholds',
           'LEAKS=6'], suite : 'alloc-fail', timeout : 1200, priority : 10)
  test('alloc-fail-animate', find_program('sh'), args : [alloc_sh, allocfail_exe, alloc_root, 'animate', '1', '5'],
    env : ['LOADERS=rc_renderer_create,rc_anim_forced'], suite : 'alloc-fail', timeout : 1200)
  test('alloc-fail-log', find_program('sh'), args : [alloc_sh, allocfail_exe, alloc_root, 'log', '1', '1000000'],
    env : ['LOADERS=rc_config_load_mission'], suite : 'alloc-fail', timeout : 1200)
  test('alloc-fail-sweep', find_program('sh'), args : [alloc_sh, allocfail_exe, alloc_root, 'sweep'],
    suite : 'alloc-fail', timeout : 1200)
  test('alloc-fail-optimize', find_program('sh'), args : [alloc_sh, allocfail_exe, alloc_root, 'optimize', '1', '61'],
    suite : 'alloc-fail', timeout : 1200)
  test('alloc-fail-frf-csv', find_program('sh'), args : [alloc_sh, allocfail_exe, alloc_root, 'frf-csv'],
    suite : 'alloc-fail', timeout : 1200)
endif
subdir('bench')
subdir('rig')
subdir('fuzz')
# Fig. 12 trends of the reference scooter that its test requires ('1') or
# only reports ('-'): rises with front damping, front over rear damping,
# interior rear-stiffness minimum, softer front lowers I0 (README.md)
paper_trends = '---1'
subdir('fit')

test('readme-tables', find_program('python3'),
  args : [files('readme_tables.py'), ridecomfort_exe, meson.project_source_root()],
  suite : 'cli', timeout : 300)

test('analyze-independent', find_program('python3'),
  args : [files('check_analyze.py'), ridecomfort_exe, meson.project_source_root()],
  suite : 'cli', timeout : 120)

# simulate's frequency-domain PSDs from linearize in plain Python; same seed byte-identical
test('simulate-independent', find_program('python3'),
  args : [files('check_simulate.py'), ridecomfort_exe, meson.project_source_root()],
  suite : 'cli', timeout : 300)

# every shipped template x every subset of the shipped missions (and a user-written one)
test('report-missions', find_program('python3'),
  args : [files('report_missions.py'), ridecomfort_exe, meson.project_source_root()],
  suite : 'cli', timeout : 900)

# every word of the report, the summary and a comparison sheet inside the text block, none over another
test('report-margins', find_program('python3'),
  args : [files('report_margins.py'), ridecomfort_exe, meson.project_source_root()],
  suite : 'cli', timeout : 300)

# a template's sweep figure: data equal to `ridecomfort sweep`, bad set: items at their file:line:col
test('report-sweep', find_program('python3'),
  args : [files('check_report_sweep.py'), ridecomfort_exe, meson.project_source_root()],
  suite : 'cli', timeout : 300)

test('compare', find_program('python3'),
  args : [files('check_compare.py'), ridecomfort_exe, meson.project_source_root()],
  suite : 'cli', timeout : 300)

test('simulate-cli', find_program('sh'), args : [files('simulate_cli.sh'), ridecomfort_exe, meson.project_source_root()],
  suite : 'cli', timeout : 300)
test('sweep', find_program('sh'), args : [files('sweep.sh'), ridecomfort_exe, meson.project_source_root()],
  suite : 'cli', timeout : 600)

# the optimiser against a fine sweep (625 designs through the same evaluation)
test('optimize', executable('test_optimize', 'test_optimize.c', c_args : test_args,
    dependencies : [ridecomfort_dep], include_directories : pub_inc),
  suite : 'unit', timeout : 120)

# Built, not run: `./build/tests/optimize_study` prints the README's optimize study
executable('optimize_study', 'optimize_study.c', c_args : test_args,
  dependencies : [ridecomfort_dep], include_directories : pub_inc)

test('optimize-cli', find_program('python3'),
  args : [files('check_optimize.py'), ridecomfort_exe, meson.project_source_root()],
  suite : 'cli', timeout : 600)

test('slurm', find_program('sh'), args : [files('slurm.sh'), ridecomfort_exe, meson.project_source_root()],
  suite : 'cluster', timeout : 300)
# Exported symbols (nm -D) against the RC_API declarations of the public headers.
nm = find_program('nm')
test('api-symbols', find_program('python3'),
  args : [files('check_api.py'), nm.full_path(), ridecomfort_lib, meson.project_source_root() / 'include' / 'ridecomfort'],
  suite : 'api')

# The umbrella header compiles and links as C++ (extern "C" guards).
if add_languages('cpp', required : false, native : false)
  test('api-cxx', executable('test_api_cxx', 'test_api_cxx.cpp',
    dependencies : [ridecomfort_dep], override_options : ['cpp_std=c++17']), suite : 'api')
endif

# Install into a temporary destdir, move it, build examples/ against the
# installed pkg-config file, run the installed command outside the source tree.
# a sanitized library needs the example linked with the same runtime
install_env = environment()
if get_option('b_sanitize') != 'none'
  install_env.set('RC_EXAMPLE_CFLAGS', '-fsanitize=' + get_option('b_sanitize'))
endif
test('install', find_program('sh'),
  args : [files('install.sh'), meson.project_build_root(), meson.project_source_root()],
  env : install_env,
  depends : [ridecomfort_exe, ridecomfort_lib], suite : 'install', timeout : 600)

# The renderer plugin: loaded by animate only; a missing one is a named error.
test('plugin', find_program('sh'), args : [files('plugin.sh'), ridecomfort_exe, meson.project_source_root()],
  depends : [render_plugin], suite : 'cli', timeout : 300)

# Manual pages (man -l, every option documented) and bash completion.
test('docs', find_program('sh'),
  args : [files('docs.sh'), ridecomfort_exe, meson.project_build_root() / 'doc', meson.project_source_root() / 'doc' / 'completion' / 'ridecomfort.bash'],
  depends : man_pages, suite : 'docs', timeout : 120)

# results.json of a real analyze run against the shipped JSON Schema.
test('results-schema', find_program('python3'),
  args : [files('check_schema.py'), ridecomfort_exe, meson.project_source_root()], suite : 'cli', timeout : 300)

test('api-docs', find_program('sh'),
  args : [files('api_docs.sh'), doxyfile],
  suite : 'docs', timeout : 120)

# Every function in src/ within 80 lines, brace to brace (issue 8: split where a
# name explains a step); the script's allow-list names each exception and why.
test('function-length', find_program('python3'),
  args : [files('check_function_length.py'), meson.project_source_root()], suite : 'style')

# Every tracked source, script and build file carries the GPL-3.0-or-later SPDX
# line (C, Python, shell, meson, templates, suppressions, man page sources; the
# script's docstring lists what is exempt and why); its self-test shows it fails
# on a file without the line.
test('spdx', find_program('python3'),
  args : [files('check_spdx.py'), meson.project_source_root()], suite : 'style')
test('spdx-self-test', find_program('python3'),
  args : [files('check_spdx.py'), '--self-test'], suite : 'style')
