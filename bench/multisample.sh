#!/usr/bin/env bash
# Multisampled windows: the pass against VTK's own shading at 0, 4 and 8 samples, 1920x1080, in
# one process (tableshade render --compare: FRAMES frame pairs, in turn), REPEATS processes;
# medians over the processes of each one's medians. With each row, what the pass's last frame
# read back and how many of its pixels were edge pixels (--stats). Writes
# bench/results/multisample.tsv.
# Usage: bash bench/multisample.sh [build-dir]   (default build/; run scripts/run.sh first)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
tableshade=$build/src/cli/tableshade
frames=${FRAMES:-15}
repeats=${REPEATS:-3}
# As in end_to_end.sh: glibc's heap trimming off, so that neither window pays for the other's.
export GLIBC_TUNABLES=${GLIBC_TUNABLES-glibc.malloc.trim_threshold=536870912:glibc.malloc.top_pad=67108864}
out=$root/bench/results
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

scenes=(
  "bunny+sphere, headlight|$root/data/bunny.ply --extra-sphere --lights headlight"
  "bunny+sphere, light kit|$root/data/bunny.ply --extra-sphere --lights kit"
  "sphere 100k, light kit|sphere:100000 --lights kit"
)
printf 'scene\tasked samples\tsamples\tpass ms\tVTK ms\tratio\tG-buffer\tread-back\tshade\tcomposite\tcovered\tedge pixels\tread-back bytes\tedge read-back bytes\n' >"$out/multisample.tsv"
for scene in "${scenes[@]}"; do
  name=${scene%%|*}
  read -r -a args <<<"${scene#*|}"
  for samples in 0 4 8; do
    : >"$work/rows"
    for ((r = 0; r < repeats; ++r)); do
      xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" "$tableshade" render "${args[@]}" \
        --model vtk --size 1920x1080 --multisamples "$samples" --frames "$frames" --compare \
        --stats "$work/stats" -o "$work/frame.png" 2>&1 >/dev/null |
        sed -n 's/.*pass median frame \([0-9.]*\) ms, native median frame \([0-9.]*\) ms, median ratio \([0-9.]*\) (G-buffer \([0-9.]*\), read-back \([0-9.]*\), shade \([0-9.]*\), composite \([0-9.]*\);.*/\1 \2 \3 \4 \5 \6 \7/p' >>"$work/rows"
    done
    row=$(for c in 1 2 3 4 5 6 7; do awk -v c=$c '{ print $c }' "$work/rows" | median; done | paste -sd '\t')
    stat() { awk -v k="$1" '$1 == k { print $2 }' "$work/stats"; }
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$name" "$samples" "$(stat multisamples)" "$row" \
      "$(stat covered)" "$(stat edge_pixels)" "$(stat read_back_bytes)" \
      "$(stat edge_read_back_bytes)" >>"$out/multisample.tsv"
    tail -1 "$out/multisample.tsv"
  done
done
