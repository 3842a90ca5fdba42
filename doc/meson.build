# SPDX-License-Identifier: GPL-3.0-or-later
# Manual pages (scdoc sources, roff generated at build time) and bash completion.
scdoc = find_program('scdoc')
man_pages = []
foreach cmd : ['', '-modes', '-linearize', '-analyze', '-fit', '-report', '-animate', '-compare', '-simulate',
               '-sweep', '-merge', '-optimize']
  man_pages += custom_target('ridecomfort' + cmd + '.1',
    input : 'man' / 'ridecomfort' + cmd + '.1.scd',
    output : 'ridecomfort' + cmd + '.1',
    command : [scdoc],
    feed : true,
    capture : true,
    install : true,
    install_dir : get_option('mandir') / 'man1')
endforeach

bash_completion = dependency('bash-completion', required : false)
completion_dir = bash_completion.found() ? \
  bash_completion.get_variable(pkgconfig : 'completionsdir', pkgconfig_define : ['datadir', get_option('prefix') / get_option('datadir')]) : \
  get_option('prefix') / get_option('datadir') / 'bash-completion' / 'completions'
install_data('completion/ridecomfort.bash', rename : 'ridecomfort', install_dir : completion_dir)

# API reference (Doxygen, from the public headers' comments); checked by the
# api-docs test, built on demand: doxygen build/doc/Doxyfile.
doxyconf = configuration_data()
doxyconf.set('VERSION', meson.project_version())
doxyconf.set('SRCDIR', meson.project_source_root())
doxyconf.set('OUTDIR', meson.current_build_dir() / 'api')
doxyfile = configure_file(input : 'Doxyfile.in', output : 'Doxyfile', configuration : doxyconf)
