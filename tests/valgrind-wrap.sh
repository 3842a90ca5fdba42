#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The exe_wrapper of `meson test --setup valgrind`: C test programs run under
# memcheck; the shell test drivers run as they are, with RC_WRAPPER set, so
# that every `ridecomfort` they start runs under memcheck (not sh itself).
# Third-party leaks (fontconfig, Pango, OSMesa) are suppressed as in
# .ci/lsan.supp (tests/valgrind.supp gives the reasons).
here=$(cd "$(dirname "$0")" && pwd)
vg="valgrind -q --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite --show-leak-kinds=definite --suppressions=$here/valgrind.supp"
case $(basename "$1") in
sh|dash|bash)
    RC_WRAPPER=$vg
    export RC_WRAPPER
    exec "$@" ;;
*) exec $vg "$@" ;;
esac
