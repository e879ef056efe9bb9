#!/usr/bin/env bash
# End-to-end frame times: the pass vs VTK's own shading on the same scene in the same run,
# alternating, REPEATS times each; medians of the CLI's per-run medians. Writes
# bench/results/end_to_end.tsv and bench/results/stages.tsv, and bench/stages.png (gnuplot).
# Usage: bash bench/end_to_end.sh [build-dir]   (default build/; run scripts/run.sh first)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
tableshade=$build/src/cli/tableshade
frames=${FRAMES:-15}
repeats=${REPEATS:-3}
out=$root/bench/results
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

run() { # mesh size lights model viewer native -> prints "frame gbuffer readback shade composite"
  local mesh=$1 size=$2 lights=$3 model=$4 viewer=$5 native=$6
  xvfb-run -a -s "-screen 0 3840x2160x24" "$tableshade" render "$mesh" --size "$size" \
    --lights "$lights" --model "$model" --viewer "$viewer" --frames "$frames" $native \
    -o "$work/frame.png" 2>&1 >/dev/null |
    sed -n 's/.*median frame \([0-9.]*\) ms\( (G-buffer \([0-9.]*\), read-back \([0-9.]*\), shade \([0-9.]*\), composite \([0-9.]*\))\)\{0,1\}.*/\1 \3 \4 \5 \6/p'
}
median() { sort -g | awk '{ a[NR] = $1 } END { print (NR % 2 ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2) }'; }

printf 'mesh\ttriangles\tlights\tpass_ms\tnative_ms\tratio\tgbuffer_ms\treadback_ms\tshade_ms\tcomposite_ms\n' >"$out/end_to_end.tsv"
for mesh in sphere:50000 sphere:1000000 sphere:5000000; do
  for lights in headlight 8; do
    if [ "$lights" = headlight ]; then model=halfway viewer=infinite; else model=reflection viewer=local; fi
    : >"$work/pass" ; : >"$work/native"
    for _ in $(seq "$repeats"); do
      run "$mesh" 1920x1080 "$lights" "$model" "$viewer" "" >>"$work/pass"
      run "$mesh" 1920x1080 "$lights" "$model" "$viewer" --native >>"$work/native"
    done
    p=$(cut -d' ' -f1 "$work/pass" | median); n=$(cut -d' ' -f1 "$work/native" | median)
    stages=$(for c in 2 3 4 5; do cut -d' ' -f$c "$work/pass" | median; done | paste -sd'\t')
    count=${mesh#sphere:}; label=$([ "$lights" = headlight ] && echo 1 || echo 8)
    printf '%s\t%s\t%s\t%s\t%s\t%.2f\t%s\n' "$mesh" "$count" "$label" "$p" "$n" \
      "$(echo "$p / $n" | bc -l)" "$stages" | tee -a "$out/end_to_end.tsv"
  done
done

printf 'size\tgbuffer_ms\treadback_ms\tshade_ms\tcomposite_ms\tpass_ms\tnative_ms\n' >"$out/stages.tsv"
for size in 1280x720 1920x1080 3840x2160; do
  : >"$work/pass" ; : >"$work/native"
  for _ in $(seq "$repeats"); do
    run "$root/data/bunny.ply" "$size" kit reflection local "" >>"$work/pass"
    run "$root/data/bunny.ply" "$size" kit reflection local --native >>"$work/native"
  done
  stages=$(for c in 2 3 4 5 1; do cut -d' ' -f$c "$work/pass" | median; done | paste -sd'\t')
  printf '%s\t%s\t%s\n' "$size" "$stages" "$(cut -d' ' -f1 "$work/native" | median)" | tee -a "$out/stages.tsv"
done

if command -v gnuplot >/dev/null; then
  gnuplot <<PLOT
set terminal pngcairo size 900,560 font ",11"
set output "$root/bench/stages.png"
set title "vtkTableShadingPass per stage (bunny + sphere, light kit; Mesa llvmpipe, software GL)"
set style data histograms
set style histogram rowstacked
set style fill solid 0.85 border -1
set boxwidth 0.6
set ylabel "milliseconds per frame (median)"
set key top left
set datafile separator "\t"
plot "$out/stages.tsv" using 2:xtic(1) title "G-buffer draw", '' using 3 title "read-back", \
     '' using 4 title "CPU shade", '' using 5 title "composite", \
     '' using 0:6 with linespoints lw 2 pt 5 title "the pass (whole frame)", \
     '' using 0:7 with linespoints lw 2 pt 7 title "VTK's own shading (whole frame)"
PLOT
fi
