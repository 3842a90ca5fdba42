# SPDX-License-Identifier: GPL-3.0-or-later
# bash completion for ridecomfort: commands from `ridecomfort --help`,
# options from `ridecomfort COMMAND --help` (so they cannot drift), files
# otherwise.
_ridecomfort()
{
    local cur=${COMP_WORDS[COMP_CWORD]} exe=${COMP_WORDS[0]} cmd= i
    for ((i = 1; i < COMP_CWORD; i++)); do
        case ${COMP_WORDS[i]} in
            -*) ;;
            *) cmd=${COMP_WORDS[i]}; break ;;
        esac
    done
    if [[ -z $cmd ]]; then
        if [[ $cur == -* ]]; then
            COMPREPLY=($(compgen -W "--help --version --quiet --verbose" -- "$cur"))
        else
            COMPREPLY=($(compgen -W "$("$exe" --help 2>/dev/null | sed -n 's/^  \([a-z][a-z]*\) .*/\1/p')" -- "$cur"))
        fi
    elif [[ $cur == -* ]]; then
        COMPREPLY=($(compgen -W "$("$exe" "$cmd" --help 2>/dev/null | sed -n 's/^ *\(-[a-zA-Z], \)\{0,1\}\(--[a-z][a-z-]*\).*/\2/p')" -- "$cur"))
    else
        compopt -o filenames 2>/dev/null
        COMPREPLY=($(compgen -f -- "$cur"))
    fi
}
complete -F _ridecomfort ridecomfort
