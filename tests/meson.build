test_args = ['-DRC_SOURCE_DIR="' + meson.project_source_root() + '"']

foreach t : ['model', 'modes', 'config', 'mutations']
  exe = executable('test_' + t, 'test_' + t + '.c',
    c_args : test_args,
    dependencies : [ridecomfort_dep],
    include_directories : inc)
  test(t, exe, suite : 'unit')
endforeach

test('cli', find_program('sh'), args : [files('cli.sh'), ridecomfort_exe, meson.project_source_root()],
  suite : 'cli')
subdir('bench')
