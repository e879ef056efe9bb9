#!/usr/bin/env bash
# Every test: install, build, and run the whole CTest suite.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
tableshade_install_packages
tableshade_build
cd "$TABLESHADE_BUILD"
# No test of ours is run twice: a failure fails the run. Only ParaView's own start-up trouble
# (pvbatch hanging in its first IceT render or losing its X connection, seen with ParaView's
# standard view too) may cost a ParaView test one more run; the log names every such retry.
status=0
tableshade_with_display ctest --output-on-failure --timeout 900 "$@" || status=$?
if [ "$status" -ne 0 ] && [ -s Testing/Temporary/LastTestsFailed.log ]; then
  mapfile -t failed < <(cut -d: -f2- Testing/Temporary/LastTestsFailed.log)
  mapfile -t paraview < <(ctest -N -L '^paraview$' | sed -n 's/^ *Test *#[0-9]*: //p')
  ours=()
  for name in "${failed[@]}"; do
    printf '%s\n' "${paraview[@]}" | grep -qxF "$name" || ours+=("$name")
  done
  if [ ${#ours[@]} -gt 0 ]; then
    echo "tableshade: failed, not retried: ${ours[*]}" >&2
    exit "$status"
  fi
  echo "tableshade: retrying the ParaView tests that failed: ${failed[*]}" >&2
  status=0
  tableshade_with_display ctest --output-on-failure --timeout 900 --rerun-failed || status=$?
  echo "tableshade: ParaView tests that passed only when run again: $( [ "$status" -eq 0 ] && echo "${failed[*]}" || echo none)" >&2
fi
exit "$status"
