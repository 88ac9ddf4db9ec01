#!/usr/bin/env bash
# lut_recipe_test.sh TURF SOURCE_DIR [MARKER TABLE]: runs a colour-table recipe of
# perception/data/README.md (the fenced block after `<!-- MARKER -->`, default lut-recipe) into a
# temporary directory and checks that it rebuilds perception/data/TABLE (default sim_default.lut)
# byte for byte. The recipe's `turf` is TURF, its build/lut_training directory and its output
# table are redirected to the temporary directory.
set -euo pipefail
turf="$1"
src="$2"
marker="${3:-lut-recipe}"
table="${4:-sim_default.lut}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

recipe="$(awk -v m="<!-- $marker -->" '$0 == m { on = 1; next } on == 1 && /^```/ { on = 2; next }
               on == 2 && /^```/ { exit } on == 2 { print }' "$src/perception/data/README.md")"
[[ -n "$recipe" ]] || { echo "lut_recipe_test: no <!-- $marker --> block in perception/data/README.md"; exit 1; }
echo "$recipe" | grep -q 'lut train' || { echo "lut_recipe_test: the recipe has no 'turf lut train'"; exit 1; }

# one command per line (comments and blank lines skipped), `turf` first
while IFS= read -r line; do
  [[ "$line" =~ ^[[:space:]]*(#|$) ]] && continue
  [[ "$line" == turf\ * ]] || { echo "lut_recipe_test: recipe line does not start with turf: $line"; exit 1; }
  line="${line//build\/lut_training/$tmp/lut_training}"
  line="${line//--out perception\/data\/$table/--out $tmp/$table}"
  echo "+ $line"
  (cd "$src" && eval "\"\$turf\" ${line#turf }")
done <<< "$recipe"

if cmp "$tmp/$table" "$src/perception/data/$table"; then
  echo "lut_recipe_test: the recipe rebuilds perception/data/$table byte for byte"
else
  echo "lut_recipe_test: FAIL: the recipe's table differs from perception/data/$table"
  exit 1
fi
