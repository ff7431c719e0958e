#!/bin/sh
# Library line counts of fmbd, for reporting whether a refactor made the
# library grow (issue 16 item 6).
#
#   tools/library_lines.sh [REV] [BASE]
#
# Prints the lines of C++ (.cpp .hpp .h .cc) under each library folder at REV
# (default HEAD) and their total, then the net lines (added - deleted) of
# those files by the non-merge commits in BASE..REV whose message says
# "issue 16" (BASE defaults to bf2ae1c, where issue 16 began), one line a
# commit. Lines are counted as git stores them: blank and comment lines too.
# Run it anywhere inside the repository.
set -eu

rev=${1:-HEAD}
base=${2:-bf2ae1c}
folders="core fem modes multibody scene"

cd "$(git rev-parse --show-toplevel)"
# Pathspecs for the library's C++ files, so that both counts see the same files.
specs=""
for f in $folders; do
    for e in cpp hpp h cc; do
        specs="$specs :(glob)$f/**/*.$e"
    done
done

echo "library lines at $rev ($(git rev-parse --short "$rev"))"
total=0
for f in $folders; do
    # `git grep -c ''` counts every line of every file the pathspec matches.
    # shellcheck disable=SC2086
    n=$(git grep -c '' "$rev" -- $(echo "$specs" | tr ' ' '\n' | grep "^:(glob)$f/") \
        | awk -F: '{s += $NF} END {print s + 0}')
    printf '  %-10s %6d\n' "$f" "$n"
    total=$((total + n))
done
printf '  %-10s %6d\n' total "$total"

echo "issue-16 commits in $base..$rev, net library lines (added - deleted)"
net=0
for c in $(git log --no-merges --reverse --format=%h --grep='issue 16' "$base..$rev"); do
    # shellcheck disable=SC2086
    d=$(git show --numstat --no-renames --format= "$c" -- $specs \
        | awk '$1 != "-" {s += $1 - $2} END {print s + 0}')
    [ "$d" -eq 0 ] && continue
    printf '  %s %+6d  %s\n' "$c" "$d" "$(git log -1 --format=%s "$c" | cut -c1-60)"
    net=$((net + d))
done
printf '  %-7s %+6d\n' net "$net"
