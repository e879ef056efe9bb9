#!/usr/bin/env bash
# Every test: install, build, and run the whole CTest suite.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
tableshade_install_packages
tableshade_build
cd "$TABLESHADE_BUILD"
tableshade_with_display ctest --output-on-failure --timeout 900 "$@"
