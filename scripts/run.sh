#!/usr/bin/env bash
# The main job: install, build, and shade the bundled default scene to a PNG.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
tableshade_install_packages
tableshade_build
mkdir -p "$TABLESHADE_ROOT/out"
cd "$TABLESHADE_ROOT/out"
tableshade_with_display "$TABLESHADE_BUILD/src/cli/tableshade" "$@"
