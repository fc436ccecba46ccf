#!/usr/bin/env bash
# The comparison a user decides by: IsoTet against CGAL's make_mesh_3, TetGen and Gmsh,
# side by side on this machine, every figure from the written mesh files through one
# quality routine (isotet-quality). Optionally the scaling series on fandisk and the
# README's pictures.
#
#   bash testing/bench/compare.sh [--size F] [--approx F] [--ratio S] [--feature-angle A]
#        [--out DIR] [--scaling] [--scaling-sizes "F F ..."] [--budget SECONDS]
#        [--figures DIR] [--tool-timeout SECONDS] [--no-build] [--build-dir DIR] [--check]
#        [MODEL.off ...]
#
# F are fractions of each model's bounding-box diagonal (defaults: size 0.05, approximation
# 0.002), S the radius-edge bound (2), A the feature angle (60). Models default to the
# repository's fandisk, elephant and part. --scaling adds the series on fandisk (sizes
# 0.04 0.02 0.01 0.005 by default; a tool skips the sizes after one that took over
# --budget seconds, default 240, since each halving costs it about eight times more).
# --figures renders the three PNGs of README with pvbatch. Each mesher run is killed after
# --tool-timeout seconds (default 1800; CGAL's make_mesh_3 never ends on an open
# surface). --check (CI) fails when a row that must succeed (IsoTet, CGAL) failed or a
# figure is missing.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
here="$root/testing/bench"

size=0.05 approx=0.002 ratio=2 angle=60
out="" build="${ISOTET_BUILD_DIR:-$root/build}" figures="" scaling=0 check=0 do_build=1
scaling_sizes="0.04 0.02 0.01 0.005" budget=240 tool_timeout=1800
models=()
while [ $# -gt 0 ]; do
  case "$1" in
    --size) size=$2; shift 2 ;;
    --approx) approx=$2; shift 2 ;;
    --ratio) ratio=$2; shift 2 ;;
    --feature-angle) angle=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --build-dir) build=$2; shift 2 ;;
    --figures) figures=$2; shift 2 ;;
    --scaling) scaling=1; shift ;;
    --scaling-sizes) scaling_sizes=$2; shift 2 ;;
    --budget) budget=$2; shift 2 ;;
    --tool-timeout) tool_timeout=$2; shift 2 ;;
    --no-build) do_build=0; shift ;;
    --check) check=1; shift ;;
    -h|--help) sed -n '2,20p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "compare.sh: unknown option $1" >&2; exit 2 ;;
    *) models+=("$1"); shift ;;
  esac
done
[ ${#models[@]} -gt 0 ] || models=("$root/testing/data/fandisk.off" "$root/testing/data/elephant.off" "$root/testing/data/part.off")
out=${out:-$build/compare}
mkdir -p "$out"

if [ $do_build -eq 1 ]; then
  bash "$root/scripts/install-deps.sh" >&2
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DISOTET_BUILD_BENCHMARKS=ON >&2
  cmake --build "$build" --target isotet-mesh isotet-cgal-mesh isotet-quality >&2
fi
bin="$build/bin"
for tool in isotet-mesh isotet-cgal-mesh isotet-quality; do
  [ -x "$bin/$tool" ] || { echo "compare.sh: $bin/$tool is missing (build with -DISOTET_BUILD_BENCHMARKS=ON)" >&2; exit 1; }
done

diagonal() { # the bbox diagonal of an OFF surface
  awk 'NF==0 || $1 ~ /^#/ {next} !off && $1 ~ /OFF$/ {off=1; if (NF > 1) {nv=$2; n=1}; next} !n {nv=$1; n=1; next} k<nv {for(i=1;i<=3;i++){if(!k||$i<lo[i])lo[i]=$i; if(!k||$i>hi[i])hi[i]=$i}; k++}
       END {printf "%.17g\n", sqrt((hi[1]-lo[1])^2+(hi[2]-lo[2])^2+(hi[3]-lo[3])^2)}' "$1"
}
calc() { awk "BEGIN { printf \"%.17g\", $1 }"; }

# timed NAME COMMAND...: runs it, leaves "seconds peak_kb" in $out/NAME.time and its
# output in $out/NAME.run.log; the exit status is the command's.
timed() {
  local name=$1; shift
  /usr/bin/time -f "%e %M" -o "$out/$name.time" timeout -k 10 "$tool_timeout" "$@" > "$out/$name.run.log" 2>&1 || {
    local status=$?
    [ $status -ne 124 ] && [ $status -ne 137 ] || echo "killed after the --tool-timeout of $tool_timeout s" >> "$out/$name.run.log"
    return $status
  }
}
# timed_peer NAME FUNCTION ARGS...: the same for a function of peers.sh, in a shell of
# its own so that GNU time measures it as a process.
timed_peer() {
  local name=$1; shift
  timed "$name" bash -c 'source "$0"; "$@"' "$here/peers.sh" "$@"
}

# field KEY LINE: the value after KEY in isotet-quality's "key value" line.
field() { echo "$2" | awk -v k="$1" '{for(i=1;i<NF;i++) if($i==k) print $(i+1)}'; }

failures=0
rows=()       # the table
notes=()      # per-row remarks
csv="$out/results.csv"
echo "tool,model,size,vertices,tets,min_dihedral,max_dihedral,lt10,lt15,hausdorff,p99_edge_L,seconds,peak_mb,inverted,note" > "$csv"

# row TOOL MODEL SIZEF MESHFILE NAME NOTE: measures a written mesh and adds its row.
row() {
  local tool=$1 model=$2 sizef=$3 mesh=$4 name=$5 note=$6 L=$7 surface=$8
  local t q
  t=$(cat "$out/$name.time")
  if ! q=$("$bin/isotet-quality" "$mesh" --surface "$surface" --size "$L" --write-vtu "$out/$name-quality.vtu" 2>&1); then
    fail_row "$tool" "$model" "$sizef" "quality routine: $q"
    return
  fi
  get() { field "$1" "$q"; }
  local secs peak
  secs=$(echo "$t" | tail -1 | awk '{print $1}'); peak=$(echo "$t" | tail -1 | awk '{printf "%.0f", $2/1024}')
  local inv; inv=$(get inverted)
  [ "$inv" = 0 ] || note="$note${note:+; }$inv tets inverted or flat"
  rows+=("$(printf '| %s | %s | %s | %s | %s | %s | %s | %s | %s | %.3f | %s | %s | %s | %s |' \
    "$tool" "$model" "$sizef" "$(get vertices)" "$(get tets)" "$(get min_dihedral)" "$(get max_dihedral)" \
    "$(get lt10)" "$(get lt15)" "$(calc "$(get hausdorff)*100")" "$(get p99_edge/L)" "$secs" "$peak" "$note")")
  echo "$tool,$model,$sizef,$(get vertices),$(get tets),$(get min_dihedral),$(get max_dihedral),$(get lt10),$(get lt15),$(get hausdorff),$(get p99_edge/L),$secs,$peak,$inv,\"$note\"" >> "$csv"
}
fail_row() {
  local tool=$1 model=$2 sizef=$3 why=$4
  why=$(echo "$why" | tr '\n|' '  ' | cut -c1-160)
  rows+=("| $tool | $model | $sizef | failed | | | | | | | | | | $why |")
  echo "$tool,$model,$sizef,,,,,,,,,,,,\"failed: $why\"" >> "$csv"
  case "$tool" in IsoTet*|CGAL*) failures=$((failures + 1)) ;; esac
}

# run_all MODEL.off SIZEF TOOLS...: one mesh per tool, one row each.
run_all() {
  local surface=$1 sizef=$2; shift 2
  local model d L E
  model=$(basename "$surface" .off)
  d=$(diagonal "$surface"); L=$(calc "$sizef*$d"); E=$(calc "$approx*$d")
  local tag="$model-$sizef"
  for tool in "$@"; do
    case "$tool" in
      isotet-full)
        if timed "$tag-isotet-full" "$bin/isotet-mesh" "$surface" -o "$out/$tag-isotet-full.vtu" --size "$L" --approx "$E" \
             --facet-ratio "$ratio" --tet-ratio "$ratio" --feature-angle "$angle" --quiet; then
          row "IsoTet full" "$model" "$sizef" "$out/$tag-isotet-full.vtu" "$tag-isotet-full" "" "$L" "$surface"
          if [ "$sizef" = "$size" ]; then delaunay_limit "$model" "$out/$tag-isotet-full.vtu" "$out/$tag-isotet-full.time"; fi
        else fail_row "IsoTet full" "$model" "$sizef" "$(tail -1 "$out/$tag-isotet-full.run.log")"; fi ;;
      isotet-refine)
        if timed "$tag-isotet-refine" "$bin/isotet-mesh" "$surface" -o "$out/$tag-isotet-refine.vtu" --size "$L" --approx "$E" \
             --facet-ratio "$ratio" --tet-ratio "$ratio" --feature-angle "$angle" --optimizer none --no-perturb --quiet; then
          row "IsoTet refinement" "$model" "$sizef" "$out/$tag-isotet-refine.vtu" "$tag-isotet-refine" "" "$L" "$surface"
        else fail_row "IsoTet refinement" "$model" "$sizef" "$(tail -1 "$out/$tag-isotet-refine.run.log")"; fi ;;
      cgal-full|cgal-refine)
        local stages=full label="CGAL ODT+perturb+exude"
        [ "$tool" = cgal-refine ] && stages=refine label="CGAL refinement"
        if timed "$tag-$tool" "$bin/isotet-cgal-mesh" "$surface" "$out/$tag-$tool.mesh" --size "$L" --approx "$E" \
             --ratio "$ratio" --feature-angle "$angle" --stages "$stages" --matched-radii; then
          row "$label" "$model" "$sizef" "$out/$tag-$tool.mesh" "$tag-$tool" "" "$L" "$surface"
        else fail_row "$label" "$model" "$sizef" "$(tail -1 "$out/$tag-$tool.run.log")"; fi ;;
      tetgen)
        if timed_peer "$tag-tetgen" run_tetgen "$surface" "$out" "$tag-tetgen" "$L"; then
          row "TetGen -pq1.5/15" "$model" "$sizef" "$out/$tag-tetgen.ele" "$tag-tetgen" "keeps the input triangles" "$L" "$surface"
        else fail_row "TetGen -pq1.5/15" "$model" "$sizef" "$(tail -1 "$out/$tag-tetgen.run.log")"; fi ;;
      gmsh)
        if timed_peer "$tag-gmsh" run_gmsh "$surface" "$out" "$tag-gmsh" "$L" "$angle"; then
          row "Gmsh" "$model" "$sizef" "$out/$tag-gmsh.mesh" "$tag-gmsh" "surface classified and remeshed" "$L" "$surface"
        else fail_row "Gmsh" "$model" "$sizef" "$(tail -1 "$out/$tag-gmsh.run.log")"; fi ;;
    esac
  done
}

# The physical limit: CGAL's plain Delaunay triangulation of IsoTet's final points.
limits=()
delaunay_limit() {
  local model=$1 mesh=$2 timefile=$3 q dt total
  q=$("$bin/isotet-quality" "$mesh" --delaunay) || return 0
  dt=$(field delaunay_seconds "$q")
  total=$(tail -1 "$timefile" | awk '{print $1}')
  limits+=("$(printf '| %s | %s | %s | %.1f%% |' "$model" "$dt" "$total" "$(calc "100*$dt/$total")")")
}

header='| tool | model | size | vertices | tets | min dihedral | max dihedral | < 10° | < 15° | Hausdorff % | p99 edge/L | seconds | peak MB | note |
|---|---|---|---|---|---|---|---|---|---|---|---|---|---|'

for m in "${models[@]}"; do
  run_all "$m" "$size" isotet-full isotet-refine cgal-full cgal-refine tetgen gmsh
done

cores=$(nproc); mem=$(awk '/MemTotal/ {printf "%.0f GiB", $2/1048576}' /proc/meminfo)
echo "# IsoTet against its peers, $(date -u +%Y-%m-%d) on this machine: $cores cores, $mem"
echo
echo "Criteria relative to each model's bbox diagonal: size $size (max edge length L), approximation $approx,"
echo "radius-edge ratios $ratio, feature angle $angle. CGAL: make_mesh_3 with the radius mapping of isotet-bench"
echo "(facet_size L/sqrt 3, cell_size L sqrt 6/4, edge_size L, facet_distance eps). TetGen: -pq1.5/15 with a volume"
echo "bound of the regular tet of edge L. Gmsh: ClassifySurfaces at the feature angle, remeshed at size L, 3D"
echo "Delaunay, optimized. Every figure from the written files by isotet-quality; seconds and peak MB of each"
echo "process (GNU time), input reading and output writing included."
echo
echo "$header"
printf '%s\n' "${rows[@]}"

if [ ${#limits[@]} -gt 0 ]; then
  echo
  echo "The physical limit: CGAL's Delaunay triangulation of IsoTet's final points (spatially sorted insertion)."
  echo
  echo "| model | Delaunay seconds | IsoTet full seconds | ratio |"
  echo "|---|---|---|---|"
  printf '%s\n' "${limits[@]}"
fi

if [ $scaling -eq 1 ]; then
  fandisk="$root/testing/data/fandisk.off"
  series="$out/scaling.csv"
  echo "tool,size,tets,seconds,peak_mb" > "$series"
  declare -A over=()
  for s in $scaling_sizes; do
    for tool in isotet-full isotet-refine cgal-full cgal-refine; do
      [ -z "${over[$tool]:-}" ] || continue
      run_all "$fandisk" "$s" "$tool"
      line=$(tail -1 "$csv")
      secs=$(echo "$line" | awk -F, '{print $12}')
      if [ -n "$secs" ]; then
        label=$(echo "$line" | awk -F, '{print $1}')
        echo "$label,$s,$(echo "$line" | awk -F, '{print $5}'),$secs,$(echo "$line" | awk -F, '{print $13}')" >> "$series"
        awk -v t="$secs" -v b="$budget" 'BEGIN { exit !(t > b) }' && over[$tool]=1
      else
        over[$tool]=1
      fi
    done
  done
  echo
  echo "## Scaling on fandisk (sizes $scaling_sizes of the diagonal; a tool stops after a run over ${budget} s)"
  echo
  echo "| tool | size | tets | seconds | peak MB | tets per second |"
  echo "|---|---|---|---|---|---|"
  tail -n +2 "$series" | awk -F, '{printf "| %s | %s | %s | %s | %s | %.0f |\n", $1, $2, $3, $4, $5, $3/$4}'
  echo
  echo "Fitted exponent of seconds against tets (least squares on the logs):"
  echo
  tail -n +2 "$series" | awk -F, '{n[$1]++; x=log($3); y=log($4); sx[$1]+=x; sy[$1]+=y; sxx[$1]+=x*x; sxy[$1]+=x*y}
    END {for (t in n) if (n[t] > 1) printf "- %s: %.2f (%d sizes)\n", t, (n[t]*sxy[t]-sx[t]*sy[t])/(n[t]*sxx[t]-sx[t]^2), n[t]}' | sort
fi

if [ -n "$figures" ]; then
  mkdir -p "$figures"
  first=$(basename "${models[0]}" .off)
  pv="pvbatch --force-offscreen-rendering $here/render_figures.py"
  $pv histogram "$figures/histogram.png" "IsoTet full=$out/$first-$size-isotet-full-quality.vtu" \
    "CGAL ODT+perturb+exude=$out/$first-$size-cgal-full-quality.vtu" > "$out/figures.log" 2>&1 || failures=$((failures + 1))
  $pv cutaway "$figures/cutaway.png" "$out/$first-$size-isotet-full.vtu" >> "$out/figures.log" 2>&1 || failures=$((failures + 1))
  if [ $scaling -eq 1 ]; then
    $pv scaling "$figures/scaling.png" "$out/scaling.csv" >> "$out/figures.log" 2>&1 || failures=$((failures + 1))
  fi
  echo
  echo "Figures in $figures (log: $out/figures.log)."
fi

if [ -n "$figures" ] && [ $check -eq 1 ]; then
  for png in histogram cutaway; do
    [ -s "$figures/$png.png" ] || { echo "compare.sh: $figures/$png.png was not written" >&2; failures=$((failures + 1)); }
  done
fi
if [ $check -eq 1 ] && [ $failures -gt 0 ]; then
  echo "compare.sh: $failures required rows or figures failed" >&2
  exit 1
fi
