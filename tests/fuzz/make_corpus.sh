#!/usr/bin/env bash
# Rebuilds the fuzz seed corpus tests/fuzz/corpus/<target>/ from the fixtures under tests/data and
# small outputs of the Release CLI (plans, traces, printed timing, a sweep's meta file).
#   cmake --build --preset release --target trussmorph && tests/fuzz/make_corpus.sh
# Deterministic: the same build writes the same files.
set -euo pipefail
cd "$(dirname "$0")/../.."
cli=${TRUSSMORPH_CLI:-./build/release/experiments/trussmorph}
out=tests/fuzz/corpus
data=tests/data
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

rm -rf "$out"
for t in structure_json plan_json trace_csv timing_ini mechanics_ini start_file sweep_spec sweep_meta structure_ref; do
  mkdir -p "$out/${t}_fuzz"
done

# Structure files: the good and bad fixtures, and small generated ones.
for f in "$data"/*.json "$data"/bad/*.json "$data"/hostile/coordinate-*.json "$data"/hostile/nul-then-garbage.json; do
  [ "$(basename "$f")" = expected.json ] || cp "$f" "$out/structure_json_fuzz/$(basename "$f")"
done
"$cli" generate box:2x2x1 -o "$out/structure_json_fuzz/box-2x2x1.json"
"$cli" generate tower:3 -o "$out/structure_json_fuzz/tower-3.json"
"$cli" generate random:cubes=5,seed=1 -o "$out/structure_json_fuzz/random-5.json"

# Plans of small pairs, and a trace of each with two robots.
for pair in "box:2x1x1 tower:2" "tower:3 random:cubes=3,seed=2"; do
  read -r s t <<<"$pair"
  name=$(echo "$s-$t" | tr ':=,' '---')
  "$cli" plan "$s" "$t" -o "$out/plan_json_fuzz/$name.json" >/dev/null
  "$cli" simulate "$out/plan_json_fuzz/$name.json" --robots 2 --policy window \
    --trace "$out/trace_csv_fuzz/$name.csv" >/dev/null
done
cp "$data"/hostile/plan-top-level-array.json "$out/plan_json_fuzz/"
cp "$data"/agents/trace_*.csv "$out/trace_csv_fuzz/"

# Timing files: the fixtures and the full default set as printed.
cp "$data"/agents/*.ini "$data"/hostile/timing-*.ini "$out/timing_ini_fuzz/"
"$cli" simulate G1 G2 --print-timing >"$out/timing_ini_fuzz/defaults.ini"

# Mechanics files: the full default set as printed, the hostile fixtures.
cp "$data"/hostile/mechanics-*.ini "$out/mechanics_ini_fuzz/"
"$cli" analyse G1 --print-mechanics >"$out/mechanics_ini_fuzz/defaults.ini"

# Start files: the first byte is the robot count less one (the target fuzzes a 3x3x1 box).
for f in "$data"/agents/starts_*.txt; do
  { printf '\001'; cat "$f"; } >"$out/start_file_fuzz/$(basename "$f")"
done
printf '\002depot\n(0,0,0)-(1,0,0)\n(1,0,0)-(2,0,0)\n' >"$out/start_file_fuzz/two-bars.txt"

# Sweep specs and the meta file of a small sweep.
cp "$data"/sweeps/*.json "$out/sweep_spec_fuzz/"
printf '{"pairs":["G1->G2","random:cubes=4,count=2,seed=3",{"source":"box:2x1x1","target":"tower:2"}],"robots":[1,3],"policies":["sequential","window"],"replicates":1,"base_seed":5,"timings":[{"name":"slow","set":{"grip_s":4}}]}\n' \
  >"$out/sweep_spec_fuzz/every-key.json"
"$cli" sweep --pair 'G1->G2' --robots 1,2 -o "$scratch/runs.csv" -j 1 --quiet >/dev/null
cp "$scratch/runs.meta.json" "$out/sweep_meta_fuzz/one-pair.json"
"$cli" sweep --pair 'G1->G2' --robots 1,2 --shard 0/2 -o "$scratch/shard/runs.csv" -j 1 --quiet >/dev/null
cp "$scratch"/shard/*.meta.json "$out/sweep_meta_fuzz/shard.json"

# Pairs as given to --pair.
i=0
for ref in 'G1->G2' 'box:3x3x2->tower:4' 'random:cubes=40,count=3,seed=7' 'random:cubes=3,seed=1->box:1x1x1' \
           'post.json->G1' 'sub/../a.json->./b.json' 'all-builtin' 'tower:2->random:cubes=2,seed=9'; do
  printf '%s' "$ref" >"$out/structure_ref_fuzz/ref-$i"
  i=$((i + 1))
done
du -sh "$out"
