#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The exe_wrapper of `meson test --setup valgrind`. C test programs run under
# memcheck. A test driver (sh or python3) runs as it is, not under memcheck,
# but every argument that names the ridecomfort executable is replaced by a
# script that runs it under memcheck: each ridecomfort a driver starts is
# memchecked, whatever the driver (the pid is kept, so kill tests still work).
# A memcheck error is exit status 99 (not one of ridecomfort's statuses), and
# its report goes to stderr. Third-party leaks and loader noise are suppressed
# by tests/valgrind.supp (each entry with its reason).
# RC_TEST_FRAMES (set by the setup) makes the drivers render short animation
# loops, RC_TEST_MISSION_SUBSETS=few makes report-missions run fewer mission
# sets, RC_TEST_SIM_SECONDS makes test_simulate cut its rides (and leave out
# the checks of statistics tuned for the long records, see test_simulate.c);
# what they check of each run is otherwise unchanged.
here=$(cd "$(dirname "$0")" && pwd)
vg="valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite --show-leak-kinds=definite --suppressions=$here/valgrind.supp"
case $(basename "$1") in
sh|dash|bash|python3*) ;;
*) exec $vg "$@" ;;
esac
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for a do
    shift
    if [ "${a##*/}" = ridecomfort ] && [ -f "$a" ] && [ -x "$a" ]; then
        real=$(cd "$(dirname "$a")" && pwd)/ridecomfort
        printf '#!/bin/sh\nexec %s "%s" "$@"\n' "$vg" "$real" >"$tmp/ridecomfort"
        chmod +x "$tmp/ridecomfort"
        a=$tmp/ridecomfort
    fi
    set -- "$@" "$a"
done
"$@"
