#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The generated manual pages read without warnings (man -l), each subcommand
# has one that names every option of its --help, and the bash completion
# completes commands and options.
# Usage: docs.sh RIDECOMFORT MAN_DIR COMPLETION
set -u
rc=$1
mandir=$2
completion=$3
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmds=$("$rc" --help | sed -n 's/^  \([a-z][a-z]*\) .*/\1/p')
[ -n "$cmds" ] || { echo "FAIL: no commands in --help"; exit 1; }
for page in ridecomfort $(for c in $cmds; do echo "ridecomfort-$c"; done); do
    f="$mandir/$page.1"
    [ -s "$f" ] || { echo "FAIL: no manual page $page.1"; fail=1; continue; }
    MANWIDTH=80 man --warnings -l "$f" >"$tmp/page" 2>"$tmp/warn" || { echo "FAIL: man -l $page.1"; fail=1; }
    [ -s "$tmp/warn" ] && { echo "FAIL: man -l $page.1 warns:"; cat "$tmp/warn"; fail=1; }
    grep -q "^NAME" "$tmp/page" || { echo "FAIL: $page.1 has no NAME section"; fail=1; }
    case $page in
        ridecomfort-*)
            c=${page#ridecomfort-}
            for o in $("$rc" "$c" --help | sed -n 's/^ *\(-[a-zA-Z], \)\{0,1\}\(--[a-z][a-z-]*\).*/\2/p'); do
                grep -q -- "$o" "$tmp/page" || { echo "FAIL: $page.1 does not document $o"; fail=1; }
            done ;;
        *)
            for c in $cmds; do grep -q "ridecomfort-$c(1)" "$tmp/page" || { echo "FAIL: ridecomfort.1 misses $c"; fail=1; }; done ;;
    esac
done

# completion: commands, then a command's options
cat >"$tmp/c.bash" <<EOS
. "$completion"
ridecomfort() { "$rc" "\$@"; }
COMP_WORDS=(ridecomfort re); COMP_CWORD=1; _ridecomfort; echo "\${COMPREPLY[*]}"
COMP_WORDS=(ridecomfort report --te); COMP_CWORD=2; _ridecomfort; echo "\${COMPREPLY[*]}"
EOS
sed -i "s|^ridecomfort() .*||" "$tmp/c.bash"
sed -i "s|COMP_WORDS=(ridecomfort |COMP_WORDS=($rc |" "$tmp/c.bash"
bash "$tmp/c.bash" >"$tmp/c.out" 2>&1 || { echo "FAIL: completion script"; cat "$tmp/c.out"; fail=1; }
[ "$(sed -n 1p "$tmp/c.out")" = "report" ] || { echo "FAIL: completion of 're'"; cat "$tmp/c.out"; fail=1; }
[ "$(sed -n 2p "$tmp/c.out")" = "--template" ] || { echo "FAIL: completion of 'report --te'"; cat "$tmp/c.out"; fail=1; }
exit $fail
