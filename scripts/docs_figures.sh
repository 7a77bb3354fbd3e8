#!/usr/bin/env bash
# Makes every figure and table of docs/images again, each with the command
# the documents give for it, so that none drifts from what the program does.
#
#   scripts/docs_figures.sh               all of them, into docs/images (about
#                                         10 minutes on 2 cores; the benchmarks
#                                         dominate)
#   scripts/docs_figures.sh --no-timings  only those the program makes the same
#                                         every time (no benchmark)
#   scripts/docs_figures.sh --check DIR   CI: makes the quick tables again in DIR
#                                         and compares them with docs/images
#                                         (their wall_s column aside), and checks
#                                         that this list names every file of
#                                         docs/images; exit 1 on a difference
#   scripts/docs_figures.sh --list        each file with its kind
#
# Kinds: "compared" tables are made again and compared by --check (a second
# or two each); "made" pictures and tables are the same bits on one machine
# but take minutes or depend on the fonts, so they are made, not compared;
# "timing" ones hold measured times: docs/images/timings.txt records the
# commit each was made at.
#
#   SIXMAT_BIN  the program (default: build/release/bin/sixmat)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
images=$root/docs/images
sixmat=${SIXMAT_BIN:-$root/build/release/bin/sixmat}

# file|kind|recipe: the recipe is a function below, given the file's folder.
manifest=(
  "roller_starts.csv|compared|sweep_roller_starts"
  "roller_starts.png|made|sweep_roller_starts"
  "inchworm_time_step.csv|compared|sweep_inchworm_time_step"
  "inchworm_time_step.png|made|sweep_inchworm_time_step"
  "inchworm_time_step_dz.png|made|sweep_inchworm_time_step"
  "inchworm_rough_road.png|made|run_inchworm_rough_road"
  "inchworm_rough_road_progress.png|made|run_inchworm_rough_road"
  "roller_flat.png|made|run_roller_flat"
  "roller_rough_road.png|made|run_roller_rough_road"
  "menagerie.png|made|run_menagerie"
  "formula_caterpillar_rough_road.png|made|run_caterpillar_rough_road"
  "fig2_right_top.png|made|render_fig2_right_top"
  "stability_inchworm_flat.csv|made|stability_inchworm_flat"
  "stability_inchworm_flat_h.png|made|stability_inchworm_flat"
  "stability_inchworm_flat_t.png|made|stability_inchworm_flat"
  "stability_roller_flat.csv|made|stability_roller_flat"
  "stability_roller_flat_h.png|made|stability_roller_flat"
  "stability_roller_flat_t.png|made|stability_roller_flat"
  "accuracy_inchworm_flat.csv|timing|accuracy_inchworm_flat"
  "accuracy_inchworm_flat.png|timing|accuracy_inchworm_flat"
  "accuracy_inchworm_flat_behaviour.png|timing|accuracy_inchworm_flat"
  "accuracy_roller_flat.csv|timing|accuracy_roller_flat"
  "accuracy_roller_flat.png|timing|accuracy_roller_flat"
  "accuracy_roller_flat_behaviour.png|timing|accuracy_roller_flat"
  "accuracy_inchworm_rough_road.csv|timing|accuracy_inchworm_rough_road"
  "accuracy_inchworm_rough_road.png|timing|accuracy_inchworm_rough_road"
  "accuracy_inchworm_rough_road_behaviour.png|timing|accuracy_inchworm_rough_road"
  "scale_moving.png|timing|scale_charts"
  "scale_terrain.png|timing|scale_charts"
)

# --- the recipes: each writes its files into the folder $1 ------------------
# Runs of the example worlds write more than the documents show (trajectory,
# animation, viewer page): they go to a scratch folder, the pictures are kept.
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
keep() {  # keep FOLDER FILES...: from the scratch folder into FOLDER
  local to=$1
  shift
  for f in "$@"; do cp "$scratch/$f" "$to/$f"; done
}
run_world() {  # run_world FOLDER WORLD FILES...
  local to=$1 world=$2
  shift 2
  "$sixmat" run "$root/worlds/$world.toml" --out "$scratch" --quiet
  keep "$to" "$@"
}
sweep_roller_starts() { "$sixmat" sweep "$root/worlds/sweeps/roller_starts.toml" --out "$1" >/dev/null; }
sweep_inchworm_time_step() { "$sixmat" sweep "$root/worlds/sweeps/inchworm_time_step.toml" --out "$1" >/dev/null; }
run_inchworm_rough_road() {
  run_world "$1" inchworm_rough_road inchworm_rough_road.png inchworm_rough_road_progress.png
}
run_roller_flat() { run_world "$1" roller_flat roller_flat.png; }
run_roller_rough_road() { run_world "$1" roller_rough_road roller_rough_road.png; }
run_menagerie() { run_world "$1" menagerie menagerie.png; }
run_caterpillar_rough_road() {  # docs/formulas.md section 7
  run_world "$1" caterpillar_rough_road caterpillar_rough_road.png
  mv "$1/caterpillar_rough_road.png" "$1/formula_caterpillar_rough_road.png"
}
render_fig2_right_top() {  # docs/pictures.md, Figure 2 right
  "$sixmat" render "$root/worlds/roller_right_edge.toml" --steps 430 --view top --out "$1/fig2_right_top.png"
}
stability_inchworm_flat() { "$sixmat" bench stability "$root/worlds/inchworm_flat.toml" --out "$1" >/dev/null; }
stability_roller_flat() { "$sixmat" bench stability "$root/worlds/roller_flat.toml" --out "$1" >/dev/null; }
# docs/methods.md, "The charts"
accuracy_inchworm_flat() { "$sixmat" bench accuracy "$root/worlds/inchworm_flat.toml" --out "$1" >/dev/null; }
accuracy_roller_flat() {
  "$sixmat" bench accuracy "$root/worlds/roller_flat.toml" --steps 400 --out "$1" >/dev/null
}
accuracy_inchworm_rough_road() {
  "$sixmat" bench accuracy "$root/worlds/inchworm_rough_road.toml" --steps 2000 --out "$1" >/dev/null
}
scale_charts() {  # docs/performance.md: always into docs/images
  [ "$1" = "$images" ] || { echo "docs_figures.sh: the scale charts are made in docs/images only" >&2; return 1; }
  bash "$root/scripts/scale_charts.sh" >/dev/null
}

field() { local IFS='|'; read -r -a parts <<<"$1"; echo "${parts[$2]}"; }

# --- --list ------------------------------------------------------------------
if [ "${1:-}" = "--list" ]; then
  for m in "${manifest[@]}"; do printf '%-40s %s\n' "$(field "$m" 0)" "$(field "$m" 1)"; done
  exit 0
fi

# --- --check DIR: the list is whole, the quick tables are current -----------
if [ "${1:-}" = "--check" ]; then
  out=${2:?--check needs a folder}
  rm -rf "$out" && mkdir -p "$out"
  failures=0
  listed=" "
  for m in "${manifest[@]}"; do listed+="$(field "$m" 0) "; done
  for f in "$images"/*; do
    name=$(basename "$f")
    [ "$name" = timings.txt ] && continue
    if [[ $listed != *" $name "* ]]; then
      echo "FAIL: docs/images/$name is made by no recipe of scripts/docs_figures.sh"
      failures=$((failures + 1))
    fi
  done
  declare -A done_recipes=()
  for m in "${manifest[@]}"; do
    name=$(field "$m" 0) kind=$(field "$m" 1) recipe=$(field "$m" 2)
    if [ "$kind" = timing ] && ! grep -qE "^$name [0-9a-f]{7,}" "$images/timings.txt" 2>/dev/null; then
      echo "FAIL: docs/images/timings.txt gives no commit for $name"
      failures=$((failures + 1))
    fi
    [ "$kind" = compared ] || continue
    if [ -z "${done_recipes[$recipe]:-}" ]; then
      "$recipe" "$out"
      done_recipes[$recipe]=1
    fi
    if ! /usr/bin/python3 - "$images/$name" "$out/$name" <<'PY'; then
import csv, sys
def rows(path):
    with open(path, newline="") as f:
        table = list(csv.reader(f))
    keep = [i for i, column in enumerate(table[0]) if column != "wall_s"]  # a timing
    return [[row[i] for i in keep if i < len(row)] for row in table]
kept, made = rows(sys.argv[1]), rows(sys.argv[2])
if kept != made:
    for k, (a, b) in enumerate(zip(kept, made)):
        if a != b:
            names = made[0] if k else ["column"] * len(b)
            print(f"line {k + 1}: " + "; ".join(f"{n}: {x!r} now {y!r}" for n, x, y in zip(names, a, b) if x != y)[:600])
            break
    else:
        print(f"{len(kept)} lines, now {len(made)}")
    sys.exit(1)
PY
      echo "FAIL: docs/images/$name differs from a fresh run: bash scripts/docs_figures.sh --no-timings makes it again"
      failures=$((failures + 1))
    else
      echo "ok: docs/images/$name is what the program makes now"
    fi
  done
  [ "$failures" -eq 0 ] || exit 1
  exit 0
fi

# --- making them: into docs/images -----------------------------------------
timings=yes
[ "${1:-}" = "--no-timings" ] && timings=no
[ -x "$sixmat" ] || { echo "docs_figures.sh: no program at $sixmat (build it, or set SIXMAT_BIN)" >&2; exit 2; }
commit=$(git -C "$root" rev-parse --short=12 HEAD 2>/dev/null || echo unknown)
git -C "$root" diff --quiet HEAD -- 2>/dev/null || commit="$commit+changes"
declare -A made=()
for m in "${manifest[@]}"; do
  name=$(field "$m" 0) kind=$(field "$m" 1) recipe=$(field "$m" 2)
  [ "$kind" = timing ] && [ "$timings" = no ] && continue
  if [ -z "${made[$recipe]:-}" ]; then
    echo "docs_figures.sh: $recipe"
    "$recipe" "$images"
    made[$recipe]=1
  fi
  if [ "$kind" = timing ]; then
    # The line of this file says which commit made it, and the load then.
    touch "$images/timings.txt"
    grep -v "^$name " "$images/timings.txt" >"$scratch/timings" || true
    echo "$name $commit $(date -u +%Y-%m-%d) load $(cut -d' ' -f1-3 /proc/loadavg)" >>"$scratch/timings"
    sort "$scratch/timings" >"$images/timings.txt"
  fi
done
echo "docs_figures.sh: docs/images made again ($([ "$timings" = yes ] && echo "timings included, at $commit" || echo "no timings"))"
