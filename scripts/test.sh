#!/usr/bin/env bash
# Every test: install, build, and run the whole CTest suite; then the same in the second VTK
# configuration (Debian's own VTK 9.1, in an isolated Debian 12 root: debian-vtk-root.sh).
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
source "$(dirname "${BASH_SOURCE[0]}")/debian-vtk-root.sh"
tableshade_install_packages
tableshade_build
cd "$TABLESHADE_BUILD"
# No test of ours is run twice: a failure fails the run. Only ParaView's own start-up trouble
# (pvbatch hanging in its first IceT render or losing its X connection, seen with ParaView's
# standard view too) may cost a ParaView test one more run; the log names every such retry.
tableshade_ctest() {
  local status=0
  tableshade_with_display ctest --output-on-failure --timeout 900 --parallel "$(nproc)" "$@" || status=$?
  if [ "$status" -eq 0 ] || [ ! -s Testing/Temporary/LastTestsFailed.log ]; then
    return "$status"
  fi
  mapfile -t failed < <(cut -d: -f2- Testing/Temporary/LastTestsFailed.log)
  mapfile -t paraview < <(ctest -N -L '^paraview$' | sed -n 's/^ *Test *#[0-9]*: //p')
  ours=()
  for name in "${failed[@]}"; do
    printf '%s\n' "${paraview[@]}" | grep -qxF "$name" || ours+=("$name")
  done
  if [ ${#ours[@]} -gt 0 ]; then
    echo "tableshade: failed, not retried: ${ours[*]}" >&2
    return "$status"
  fi
  echo "tableshade: retrying the ParaView tests that failed: ${failed[*]}" >&2
  status=0
  tableshade_with_display ctest --output-on-failure --timeout 900 --rerun-failed || status=$?
  echo "tableshade: ParaView tests that passed only when run again: $( [ "$status" -eq 0 ] && echo "${failed[*]}" || echo none)" >&2
  return "$status"
}
status=0
tableshade_ctest "$@" || status=$?
# Here with Debian's VTK itself (as in the root) there is no second configuration to run.
if ! tableshade_debian_vtk && [ "${TABLESHADE_VTK_ROOT_TESTS:-on}" != off ]; then
  echo "tableshade: the second configuration, Debian's VTK 9.1 in $TABLESHADE_VTK_ROOT" >&2
  tableshade_test_in_vtk_root "$@" || status=$?
fi
exit "$status"
