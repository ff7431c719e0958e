#!/usr/bin/env bash
# The issue-13 tube benchmark runs, one process at a time, into DATA_DIR
# (default tools/bench/data/tube): tube_study (MITC4, MITC9) and ccx_tube.py
# (CalculiX S8R) alternating mesh by mesh, so that a change of the machine's
# load falls on both codes alike. Each output file gets the load average
# (uptime) before and after its run as '#' lines, which tube_convergence.py
# skips. A file already present is not rerun.
#
#   tools/bench/tube_runs.sh [DATA_DIR] [RUN ...]     RUN: mitc9:48, ccx1:48, ccx2:48, mitc4:24
#
# Without RUN arguments: the set of tools/bench/README.md (12-56 around).
set -euo pipefail
cd "$(dirname "$0")/../.."
data=${1:-tools/bench/data/tube}
shift || true
runs=("$@")
if [ ${#runs[@]} -eq 0 ]; then
  runs=(mitc9:12 mitc9:16 ccx1:16 mitc9:24 ccx1:24 mitc9:32 ccx1:32 mitc9:40 ccx1:40
        mitc9:48 ccx1:48 mitc9:56 ccx1:56 mitc4:24 ccx2:24 mitc4:48 ccx2:32 ccx2:40 ccx2:48 ccx2:56)
fi
mkdir -p "$data"
study=build/release/tools/bench/tube_study
for run in "${runs[@]}"; do
  code=${run%%:*} around=${run##*:}
  case $code in
    mitc4 | mitc9) out=$data/${code}_${around}.txt cmd=("$study" --element "$code" --around "$around") ;;
    ccx1 | ccx2) out=$data/ccx_${around}_t${code#ccx}.txt
                 cmd=(/usr/bin/python3 tools/bench/ccx_tube.py --around "$around" --threads "${code#ccx}") ;;
    *) echo "tube_runs.sh: unknown run '$run' (expected mitc4:N, mitc9:N, ccx1:N or ccx2:N)" >&2; exit 2 ;;
  esac
  [ -s "$out" ] && { echo "tube_runs.sh: $out present, skipped"; continue; }
  tmp=$out.partial
  exe=$study
  [ "${code#ccx}" != "$code" ] && exe=$(command -v ccx)
  blas=$(ldd "$exe" | grep -o 'libblas.so.3 => [^ ]*' | sed 's/.*=> //')
  { echo "# blas: libblas.so.3 => $(readlink -f "$blas")"; echo "# load before: $(uptime)"; "${cmd[@]}"
    echo "# load after: $(uptime)"; } > "$tmp"
  mv "$tmp" "$out"
  echo "tube_runs.sh: $(date -u +%H:%M:%S) $out: $(grep SUMMARY "$out")"
done
