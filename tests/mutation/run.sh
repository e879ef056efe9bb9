#!/usr/bin/env bash
# On demand, not in CI: applies deliberate defects, one at a time, to a copy of the sources (a
# git worktree of HEAD, or of the commit given), builds it, runs the tests of LABELS, and
# reports which tests catch each defect. Needs what scripts/test.sh installs; about 2 minutes
# a defect on two cores after a first build of about 5.
#   bash tests/mutation/run.sh [COMMIT]      (LABELS='pass|image' by default; ONLY=REGEX picks
#                                              the defects whose names match)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
commit=${1:-HEAD}
labels=${LABELS:-pass|image}
source "$root/scripts/common.sh"
# One worktree and build a commit: a build switched between commits kept tests of the other.
work=${MUTATION_DIR:-/tmp/tableshade-mutants}/$(git -C "$root" rev-parse --short "$commit")

# name | file | sed expression: each must change its file, or the defect is reported as stale.
defects=(
  "bypass: the pass never table-shades (its picking bypass always)|src/vtk/RenderSteps.cxx|s/if (s->GetRenderer()->GetSelector() != nullptr || !this->Shade || !this->TableShaded)/if (true)/"
  "unshaded: every frame drawn as without the table pass, delegates included (its refusal path always)|src/vtk/vtkTableShadingPass.cxx|s/  if (problem.kind != NestingProblem::None)/  if (true)/"
  "unlit: the G-buffer marks no surface lit|src/vtk/GBufferShaders.cxx|s/(tableLit ? 8192u : 0u)/0u/"
  "VTK's color: every surface keeps VTK's own color (the G-buffer's unlit path for all)|src/vtk/GBufferShaders.cxx|s/const bool lit = !physicallyBased \&\&/const bool lit = false \&\&/"
  "reflection: the halfway vector replaced by the reflection vector|src/core/ShadeSpan-inl.h|s/if (light.fixedHalfway)/if (false)/; s/if (in.model == SpecularModel::Halfway)/if (false)/"
  "quad depth: the quad composite writes no gl_FragDepth|src/vtk/CompositeStage.cxx|s/^  gl_FragDepth = depth;$//"
  "copy depth: the copy composite copies no depth|src/vtk/CompositeStage.cxx|s/withDepth ? GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT : GL_COLOR_BUFFER_BIT/GL_COLOR_BUFFER_BIT/"
  "specular color: the specular color dropped|src/core/ShadeSpan-inl.h|s/hn::MulAdd(specular.\\([xyz]\\), specularSum.[xyz], /(/"
  "samples alike: the multisampled composite writes each pixel's first surface into all its samples|src/vtk/MultisampledShaders.cxx|s/int mask = map == 0u ? -1 : samplesShowing(map, 0u);/int mask = -1;/"
  "no edge surfaces: the edge pixels' other surfaces are not drawn|src/vtk/MultisampledComposite.cxx|s/glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(this->Slots_.Count()));//"
  "terminators: the normal is rounded without being moved off the lights' terminators|src/vtk/GBufferShaders.cxx|s/offTerminators.empty() ? \"normalVCVSOutput\"/true ? \"normalVCVSOutput\"/"
  "every prop: the G-buffer draws every prop, those whose parts miss its keys too|src/vtk/GBufferStage.cxx|s/    else if (!GBufferDraws(prop))/    else if (false)/"
)

if [ ! -d "$work/src" ]; then
  git -C "$root" worktree add --detach "$work/src" "$commit" >/dev/null
fi
build="$work/build"
TABLESHADE_ROOT="$work/src" TABLESHADE_BUILD="$build" tableshade_build >/dev/null

run_tests() { # prints the failing tests' names, one a line
  # CTest leaves the last failures' list in place when every test passes.
  rm -f "$build/Testing/Temporary/LastTestsFailed.log"
  (cd "$build" && tableshade_with_display ctest -L "$labels" -j2 --timeout 300 >/dev/null 2>&1) || true
  if [ -s "$build/Testing/Temporary/LastTestsFailed.log" ]; then
    cut -d: -f2- "$build/Testing/Temporary/LastTestsFailed.log"
  fi
}
total=$(cd "$build" && ctest -N -L "$labels" | sed -n 's/^Total Tests: //p')
images=$(cd "$build" && ctest -N -L image | sed -n 's/^Total Tests: //p')
clean=$(run_tests)
if [ -n "$clean" ]; then
  echo "tests fail without any defect: $clean" >&2
  exit 1
fi
mapfile -t every < <(cd "$build" && ctest -N -L "$labels" | sed -n 's/^ *Test *#[0-9]*: //p')
echo "| defect | tests failing (of $total, labels $labels) | image tests failing (of $images) | still passing |"
echo "| --- | ---: | ---: | --- |"
for defect in "${defects[@]}"; do
  IFS='|' read -r name file expression <<<"$defect"
  [[ "$name" =~ ${ONLY:-.} ]] || continue
  before=$(sha1sum "$work/src/$file")
  sed -i "$expression" "$work/src/$file"
  if [ "$before" = "$(sha1sum "$work/src/$file")" ]; then
    echo "| $name | stale: the expression no longer matches $file | | |"
    continue
  fi
  if ! (cmake --build "$build" --parallel "$(nproc)" >/dev/null 2>&1); then
    echo "| $name | does not build | | |"
  else
    mapfile -t failing < <(run_tests)
    image_failing=$(printf '%s\n' "${failing[@]}" | grep -c '^image_' || true)
    mapfile -t passing < <(printf '%s\n' "${every[@]}" | grep -vxF -f <(printf '%s\n' "${failing[@]}"))
    shown=$(printf '%s, ' "${passing[@]:0:12}")
    [ ${#passing[@]} -le 12 ] || shown="$shown... (${#passing[@]})"
    echo "| $name | ${#failing[@]} | $image_failing | ${shown%, } |"
  fi
  git -C "$work/src" checkout -q -- "$file"
done
cmake --build "$build" --parallel "$(nproc)" >/dev/null 2>&1 || true
