#!/usr/bin/env bash
# The README's recipe for gating one's own planner, run as written: the
# quick start's plugin lines (copy the example, rename its type, build it
# into build/), the block marked <!-- ci-recipe:record --> and every `run:`
# line of the block marked <!-- ci-recipe:ci --> but scripts/build, in a
# scratch checkout made of links to this one (its build/ links this build's
# binary and headers). Each must exit 0, and the baseline must be of the
# renamed planner.
#
# Usage: test/app/readme_ci_recipe.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$1 bin=$2
readme=$src/README.md
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The lines of the fenced block after MARKER, comments and blanks dropped.
block_after() {
  awk -v marker="$1" '
    $0 ~ marker { armed = 1; next }
    armed && /^```/ { if (inside) exit; inside = 1; next }
    inside { print }' "$readme"
}
strip() { sed -e 's/[[:space:]]\+# .*$//' -e '/^[[:space:]]*$/d'; }

plugin_lines=$(grep -E '^(cp planners/examples/|sed -i .*my_planner\.cc|g\+\+ .*my_planner\.cc)' \
  "$readme" | strip)
record_lines=$(block_after '<!-- ci-recipe:record -->' | strip)
ci_lines=$(block_after '<!-- ci-recipe:ci -->' | sed -n 's/^ *- run: //p' | strip |
  grep -v '^scripts/build$')
for name in plugin_lines record_lines ci_lines; do
  [[ -n ${!name} ]] || { echo "readme_ci_recipe: no $name in $readme" >&2; exit 1; }
done
[[ $(wc -l <<<"$plugin_lines") -eq 3 ]] || {
  echo "readme_ci_recipe: expected cp, sed and g++ lines, got: $plugin_lines" >&2; exit 1; }

mkdir -p "$work/build"
for d in scripts scenarios planners reports; do ln -s "$src/$d" "$work/$d"; done
ln -s "$bin/povbench" "$work/build/povbench"
ln -s "$bin/include" "$work/build/include"
cd "$work"
run() {
  echo "+ $1"
  bash -euo pipefail -c "$1" || { echo "readme_ci_recipe: failed: $1" >&2; exit 1; }
}
while IFS= read -r line; do run "$line"; done <<<"$plugin_lines"
# The commit of my_planner.cc and the baseline happens here; CI then runs:
while IFS= read -r line; do run "$line"; done <<<"$record_lines"
rm -f build/libmy_planner.so
while IFS= read -r line; do run "$line"; done <<<"$ci_lines"
/usr/bin/python3 - ci/my-baseline.json <<'PY'
import json, sys
planners = {e["planner"] for e in json.load(open(sys.argv[1]))["episodes"]}
assert planners == {"my-planner"}, planners
PY
[[ -f ci/gate-run.json ]] || { echo "readme_ci_recipe: no ci/gate-run.json" >&2; exit 1; }
echo "readme_ci_recipe: the recipe ran as written"
