#!/usr/bin/env bash
# End-to-end frame times: the pass vs VTK's own shading on the same scene in one process
# (tableshade render --compare: FRAMES frame pairs, in turn), REPEATS processes; medians over
# the processes of each one's medians (frame times, per-pair ratio, stages). Writes
# bench/results/end_to_end.tsv, bench/results/stages.tsv (light kit), stages_headlight.tsv, and
# bench/stages.png (gnuplot, the light kit's stages).
# Usage: bash bench/end_to_end.sh [build-dir]   (default build/; run scripts/run.sh first)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
tableshade=$build/src/cli/tableshade
frames=${FRAMES:-15}
# glibc trims the heap top that llvmpipe frees at the end of a frame and faults it back in the
# next; how often depends on what else the process allocates, so one window's frames can be
# inflated by the other's (seen: VTK's 50k-sphere frame 19 ms or 52 ms beside two builds of the
# pass). Trimming off for the whole process takes that out of both windows' frames.
export GLIBC_TUNABLES=${GLIBC_TUNABLES-glibc.malloc.trim_threshold=536870912:glibc.malloc.top_pad=67108864}
repeats=${REPEATS:-3}
out=$root/bench/results
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

run() { # mesh size lights model viewer -> "pass native ratio gbuffer readback shade composite"
  local mesh=$1 size=$2 lights=$3 model=$4 viewer=$5
  xvfb-run -a -s "-screen 0 3840x2160x24 -noreset" "$tableshade" render "$mesh" --size "$size" \
    --lights "$lights" --model "$model" --viewer "$viewer" --frames "$frames" --compare \
    -o "$work/frame.png" 2>&1 >/dev/null |
    sed -n 's/.*pass median frame \([0-9.]*\) ms, native median frame \([0-9.]*\) ms, median ratio \([0-9.]*\) (G-buffer \([0-9.]*\), read-back \([0-9.]*\), shade \([0-9.]*\), composite \([0-9.]*\);.*/\1 \2 \3 \4 \5 \6 \7/p'
}
median() { sort -g | awk '{ a[NR] = $1 } END { print (NR % 2 ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2) }'; }
# Medians over the runs of columns 1..7 of "$work/runs", tab-separated.
medians() { for c in 1 2 3 4 5 6 7; do cut -d' ' -f$c "$work/runs" | median; done | paste -sd'\t'; }

printf 'mesh\ttriangles\tlights\tpass_ms\tnative_ms\tratio\tgbuffer_ms\treadback_ms\tshade_ms\tcomposite_ms\n' >"$out/end_to_end.tsv"
for mesh in sphere:50000 sphere:1000000 sphere:5000000; do
  for lights in headlight 8; do
    if [ "$lights" = headlight ]; then model=halfway viewer=infinite; else model=reflection viewer=local; fi
    : >"$work/runs"
    for _ in $(seq "$repeats"); do
      run "$mesh" 1920x1080 "$lights" "$model" "$viewer" >>"$work/runs"
    done
    count=${mesh#sphere:}; label=$([ "$lights" = headlight ] && echo 1 || echo 8)
    printf '%s\t%s\t%s\t%s\n' "$mesh" "$count" "$label" "$(medians)" | tee -a "$out/end_to_end.tsv"
  done
done

# The small scene: the bunny alone, under a light kit (stages.tsv, plotted) and a headlight.
for lights in kit headlight; do
  if [ "$lights" = kit ]; then file=stages.tsv model=reflection viewer=local
  else file=stages_headlight.tsv model=halfway viewer=infinite; fi
  printf 'size\tpass_ms\tnative_ms\tratio\tgbuffer_ms\treadback_ms\tshade_ms\tcomposite_ms\n' >"$out/$file"
  for size in 1280x720 1920x1080 3840x2160; do
    : >"$work/runs"
    for _ in $(seq "$repeats"); do
      run "$root/data/bunny.ply" "$size" "$lights" "$model" "$viewer" >>"$work/runs"
    done
    printf '%s\t%s\n' "$size" "$(medians)" | tee -a "$out/$file"
  done
done

if command -v gnuplot >/dev/null; then
  gnuplot <<PLOT
set terminal pngcairo size 900,560 font ",11"
set output "$root/bench/stages.png"
set title "vtkTableShadingPass per stage (bunny, light kit; in one process with VTK's own; Mesa llvmpipe, software GL)"
set style data histograms
set style histogram rowstacked
set style fill solid 0.85 border -1
set boxwidth 0.6
set xrange [0.4:3.6]
set offsets 0, 0, graph 0.1, 0
set ylabel "milliseconds per frame (median)"
set key top left
set datafile separator "\t"
plot "$out/stages.tsv" using 5:xtic(1) title "G-buffer draw", '' using 6 title "read-back (shading alongside)", \
     '' using 7 title "CPU shade (after the read-back)", '' using 8 title "composite", \
     '' using 0:2 with linespoints lw 2 pt 5 title "the pass (whole frame)", \
     '' using 0:3 with linespoints lw 2 pt 7 title "VTK's own shading (whole frame)"
PLOT
fi
