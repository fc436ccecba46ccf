# peers.sh -- wrappers around the peer meshers (TetGen, Gmsh) used for the
# side-by-side comparison with IsoTet.  Meant to be sourced:
#
#   source testing/bench/peers.sh
#   run_tetgen IN.off OUTDIR NAME L                  -> OUTDIR/NAME.node, .ele
#   run_gmsh   IN.off OUTDIR NAME L FEATURE_ANGLE    -> OUTDIR/NAME.mesh (MEDIT)
#
# IN.off is a closed triangle surface, L the target edge length and
# FEATURE_ANGLE the sharp-edge angle in degrees (e.g. 60).
#
# On success a function prints nothing and returns 0.  On failure it returns
# non-zero (1: the mesher failed, 2: bad arguments or missing tool) and prints
# one line "run_xxx: NAME: reason" on stderr; no result file is left behind.
# Either way the mesher's own output is kept in OUTDIR/NAME.log.
#
# Each function body runs in a subshell, so calling it changes no option,
# variable or working directory of the caller, and relative paths are taken
# from the caller's working directory.  The meshers run in a private
# temporary directory that is removed on return; nothing is written next to
# the input.  They run under "timeout --foreground" (so that they stay in the
# caller's process group and an interrupt of the comparison stops them too),
# with SIGKILL 10 s after the time limit because Gmsh catches SIGTERM, and
# their output is capped because a looping Gmsh can write gigabytes of log.
#
# Optional environment knobs (read at call time):
#   PEERS_TIMEOUT      wall-clock limit per mesher run in seconds (600)
#   PEERS_LOG_MAX      cap on a mesher's log in bytes (64 MiB); a mesher that
#                      writes more is stopped by SIGPIPE and reported
#   PEERS_TETGEN       tetgen executable (tetgen)
#   PEERS_GMSH         gmsh executable (gmsh)
#   PEERS_PYTHON       python3 used for the OFF -> MSH conversion (python3)
#   PEERS_VOLUME_TOL   run_gmsh fails when the volume of its mesh differs
#                      from the volume enclosed by the input by more than
#                      this fraction (0.05); 0 disables the check
#   PEERS_GMSH_PRE     extra .geo statements inserted before ClassifySurfaces
#                      (options read by the classification, for instance
#                      'Mesh.ReparamMaxTriangles = 1000;')
#   PEERS_GMSH_EXTRA   extra .geo statements inserted before "Mesh 3;"
#                      (they override the options below, for instance
#                      'Mesh.MeshSizeFromCurvature = 12;')

# _peers_defaults: fill in the knobs that are not set.
_peers_defaults() {
    : "${PEERS_TIMEOUT:=600}" "${PEERS_LOG_MAX:=67108864}"
    : "${PEERS_TETGEN:=tetgen}" "${PEERS_GMSH:=gmsh}" "${PEERS_PYTHON:=python3}"
    : "${PEERS_VOLUME_TOL:=0.05}"
}

# _peers_fail FUNC NAME REASON...: one-line reason on stderr, status 1.
_peers_fail() {
    local fn=$1 name=$2 msg
    shift 2
    msg=$*
    msg=${msg//$'\n'/ }
    printf '%s: %s: %s\n' "$fn" "$name" "$msg" >&2
    return 1
}

# _peers_is_pos X: X is a positive decimal number.
_peers_is_pos() {
    [[ $1 =~ ^[0-9]*\.?[0-9]+([eE][-+]?[0-9]+)?$ ]] &&
        awk -v x="$1" 'BEGIN { exit !(x + 0 > 0) }'
}

# _peers_check_args FUNC IN OUTDIR NAME L TOOL...: validate the common
# arguments, check that the tools exist and create OUTDIR.
_peers_check_args() {
    local fn=$1 in=$2 outdir=$3 name=$4 len=$5 tool
    shift 5
    [[ -n $name && $name != */* ]] || { _peers_fail "$fn" "${name:-?}" "bad NAME '$name'"; return; }
    [[ -f $in && -r $in ]] || { _peers_fail "$fn" "$name" "cannot read input '$in'"; return; }
    _peers_is_pos "$len" || { _peers_fail "$fn" "$name" "bad edge length '$len'"; return; }
    for tool in "$@"; do
        command -v "$tool" >/dev/null || { _peers_fail "$fn" "$name" "'$tool' not found"; return; }
    done
    mkdir -p -- "$outdir" || { _peers_fail "$fn" "$name" "cannot create '$outdir'"; return; }
}

# _peers_run LOG DIR COMMAND...: run COMMAND in DIR under the time limit,
# appending its stdout and stderr to LOG (capped at PEERS_LOG_MAX bytes).
# Returns COMMAND's status: 124 or 137 on time-out, 141 if the log cap was hit.
# The exec also keeps bash's "Aborted"/"Segmentation fault" notices out.
_peers_run() {
    local log=$1 dir=$2
    shift 2
    { cd "$dir" && exec timeout --foreground -k 10 "$PEERS_TIMEOUT" "$@"; } 2>&1 |
        head -c "$PEERS_LOG_MAX" >>"$log"
    return "${PIPESTATUS[0]}"
}

# _peers_status TOOL RC: describe a non-zero exit status of _peers_run.
_peers_status() {
    case $2 in
        124 | 137) echo "$1 timed out after ${PEERS_TIMEOUT}s" ;;
        141) echo "$1 stopped: its output exceeded $PEERS_LOG_MAX bytes (runaway loop?)" ;;
        *) if (($2 > 128)); then
               echo "$1 died with signal $(($2 - 128)) ($(kill -l $(($2 - 128)) 2>/dev/null))"
           else
               echo "$1 exit $2"
           fi ;;
    esac
}

# ---------------------------------------------------------------------------
# run_tetgen IN.off OUTDIR NAME L
#
# Command (in a temporary directory holding a copy of IN.off as in.off):
#
#   tetgen -pq1.5/15a<V> in.off      V = L^3 / (6 sqrt 2), printed as %.6e,
#
# V being the volume of the regular tetrahedron of edge L.  TetGen keeps the
# input surface triangles (it only splits them where the refinement inserts
# Steiner points).  in.1.node / in.1.ele become OUTDIR/NAME.node / NAME.ele.
#
# TetGen is run without -Q so that NAME.log explains failures (and under
# stdbuf -oL, else its messages are lost when it aborts).  TetGen 1.5.0 as
# packaged by Debian aborts (uncaught exception, signal 6) on most input
# errors, often without a message; when it stopped inside a stage a second
# run "tetgen -d" (self-intersection check) names the intersecting faces.
run_tetgen() (
    # The caller's errexit, nounset or pipefail must not cut the error
    # handling (pipefail would also make bash report a crashed mesher).
    set +eu +o pipefail
    fn=run_tetgen
    _peers_defaults
    [[ $# -eq 4 ]] || { _peers_fail $fn "${3:-?}" "usage: run_tetgen IN.off OUTDIR NAME L"; exit 2; }
    in=$1 outdir=$2 name=$3 len=$4
    _peers_check_args $fn "$in" "$outdir" "$name" "$len" "$PEERS_TETGEN" timeout stdbuf || exit 2

    log=$outdir/$name.log
    rm -f -- "$outdir/$name.node" "$outdir/$name.ele"
    tmp=$(mktemp -d "${TMPDIR:-/tmp}/peers-tetgen.XXXXXX") || exit 2
    trap 'rm -rf -- "$tmp"' EXIT
    cp -- "$in" "$tmp/in.off" || { _peers_fail $fn "$name" "cannot copy input"; exit 2; }

    vol=$(awk -v l="$len" 'BEGIN { printf "%.6e", l * l * l / (6 * sqrt(2)) }')
    flags="-pq1.5/15a$vol"
    echo "# $PEERS_TETGEN $flags $in   (L = $len)" >"$log"
    _peers_run "$log" "$tmp" stdbuf -oL "$PEERS_TETGEN" "$flags" in.off
    rc=$?

    # Success: exit 0 and a non-empty tet mesh.
    ntet=$(awk 'NF { print $1 + 0; exit }' "$tmp/in.1.ele" 2>/dev/null)
    if [[ $rc -eq 0 && ${ntet:-0} -gt 0 && -s $tmp/in.1.node ]]; then
        mv -f -- "$tmp/in.1.node" "$outdir/$name.node" &&
            mv -f -- "$tmp/in.1.ele" "$outdir/$name.ele" && exit 0
        rm -f -- "$outdir/$name.node" "$outdir/$name.ele"
        _peers_fail $fn "$name" "cannot write results to '$outdir'"
        exit 1
    fi

    # Failure: find the reason in TetGen's messages (not in our '#' lines).
    case $rc in
        0) status="tetgen produced no tetrahedra" ;;
        *) status=$(_peers_status tetgen $rc) ;;
    esac
    case $rc in 124 | 137 | 141) _peers_fail $fn "$name" "$status"; exit 1 ;; esac
    msgs=$(grep -v '^#' "$log")
    # An explicit error message ...
    msg=$(grep -m 1 -E '^(Error|Found|Expected|Syntax error)|Assertion' <<<"$msgs")
    if [[ -z $msg && $rc -ne 0 ]]; then
        # ... else the last top-level line (no timing lines, no indented
        # details, no C++ runtime notice), which names the stage it was in.
        msg=$(grep -vE '^(terminate called| )|seconds|^$' <<<"$msgs" | tail -n 1)
        case $msg in
            *... | Opening*)
                # Stopped inside a stage (typically "Constrained Delaunay..."
                # when facets cross): look for self-intersections.
                echo "# $PEERS_TETGEN -d in.off   (self-intersection check)" >>"$log"
                _peers_run "$log" "$tmp" stdbuf -oL "$PEERS_TETGEN" -d in.off
                nint=$(sed -n 's/^!! Found \([0-9]*\) pairs of faces are intersecting.*/\1/p' "$log")
                if [[ -n $nint ]]; then
                    msg="self-intersecting input surface ($nint pairs of intersecting faces)"
                else
                    msg="stopped during '${msg%...}'"
                fi ;;
        esac
    fi
    warn=$(grep -m 1 '^Warning' <<<"$msgs")
    msg=$(tr -s ' ' <<<"$status${msg:+: $msg}${warn:+ [$warn]}")
    _peers_fail $fn "$name" "${msg% }"
    exit 1
)

# ---------------------------------------------------------------------------
# run_gmsh IN.off OUTDIR NAME L FEATURE_ANGLE_DEG
#
# The OFF surface is converted (exactly: shared vertices, full precision) to
# a MSH 2.2 triangle mesh in.msh, then this mesh.geo is run with
# "gmsh -nt 1 mesh.geo -" in a temporary directory:
#
#   Merge "in.msh";
#   ClassifySurfaces{FEATURE_ANGLE*Pi/180, 1, 1, Pi};   // split into smooth,
#   CreateGeometry;                                     // parametrizable patches
#   Surface Loop(1) = Surface{:};
#   Volume(1) = {1};
#   Mesh.MeshSizeMax = L;              // uniform size L everywhere:
#   Mesh.MeshSizeMin = 0;              //   no clamp from below,
#   Mesh.MeshSizeFromPoints = 0;       //   no point sizes,
#   Mesh.MeshSizeFromCurvature = 0;    //   no curvature refinement
#   Mesh.Algorithm = 6;                // Frontal-Delaunay surface remeshing
#   Mesh.Algorithm3D = 1;              // Delaunay
#   Mesh.Optimize = 1;
#   Mesh 3;
#   Save "out.mesh";                   // MEDIT: Vertices, Edges, Triangles,
#                                      //        Tetrahedra
#
# out.mesh becomes OUTDIR/NAME.mesh.  Gmsh exits 1 on a meshing error; its
# first "Error" line is reported.  A mesh is also rejected when its volume
# differs from the volume enclosed by the input by more than PEERS_VOLUME_TOL
# (default 5%): at a coarse L the uniform remeshing can cut off thin parts or
# fold a badly parametrized patch, which Gmsh only reports as a warning
# ("N elements remain invalid in surface S").  The volumes are written at the
# end of NAME.log.
run_gmsh() (
    # The caller's errexit, nounset or pipefail must not cut the error
    # handling (pipefail would also make bash report a crashed mesher).
    set +eu +o pipefail
    fn=run_gmsh
    _peers_defaults
    [[ $# -eq 5 ]] || { _peers_fail $fn "${3:-?}" "usage: run_gmsh IN.off OUTDIR NAME L FEATURE_ANGLE_DEG"; exit 2; }
    in=$1 outdir=$2 name=$3 len=$4 angle=$5
    _peers_check_args $fn "$in" "$outdir" "$name" "$len" "$PEERS_GMSH" "$PEERS_PYTHON" timeout || exit 2
    _peers_is_pos "$angle" || { _peers_fail $fn "$name" "bad feature angle '$angle'"; exit 2; }

    log=$outdir/$name.log
    rm -f -- "$outdir/$name.mesh"
    tmp=$(mktemp -d "${TMPDIR:-/tmp}/peers-gmsh.XXXXXX") || exit 2
    trap 'rm -rf -- "$tmp"' EXIT

    # OFF -> MSH 2.2 (Gmsh 4.8 cannot read OFF; MSH keeps the connectivity
    # and the coordinates exactly, unlike STL).  Polygons are fanned.  The
    # enclosed volume goes to in.vol for the final check.
    err=$("$PEERS_PYTHON" - "$in" "$tmp/in.msh" "$tmp/in.vol" 2>&1 <<'PY'
import math, sys

def fail(msg):
    sys.stderr.write("cannot convert OFF: %s\n" % msg)
    sys.exit(1)

try:
    with open(sys.argv[1]) as f:
        rows = [l.split("#", 1)[0].split() for l in f]
except (OSError, UnicodeDecodeError) as e:
    fail(e)
rows = [r for r in rows if r]
if not rows or rows[0][0] != "OFF":
    fail("missing OFF header")
rows[0] = rows[0][1:]              # the counts may follow "OFF" on its line
if not rows[0]:
    rows.pop(0)
try:
    nv, nf = int(rows[0][0]), int(rows[0][1])
    body = rows[1:]
    if len(body) < nv + nf:
        fail("truncated file")
    if nv < 4 or nf < 4:
        fail("%d vertices and %d faces cannot make a closed surface" % (nv, nf))
    xyz = [tuple(float(t) for t in r[:3]) for r in body[:nv]]
    tris = []
    for r in body[nv:nv + nf]:
        n = int(r[0])
        idx = [int(t) for t in r[1:1 + n]]
        if n < 3 or len(idx) != n or min(idx) < 0 or max(idx) >= nv:
            fail("bad face '%s'" % " ".join(r))
        tris += [(idx[0], idx[k], idx[k + 1]) for k in range(1, n - 1)]
except (ValueError, IndexError) as e:
    fail(e)
if any(len(p) != 3 or not all(map(math.isfinite, p)) for p in xyz):
    fail("bad vertex coordinates")
vol = 0.0
for a, b, c in tris:
    (ax, ay, az), (bx, by, bz), (cx, cy, cz) = xyz[a], xyz[b], xyz[c]
    vol += (ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx)
            + az * (bx * cy - by * cx)) / 6
with open(sys.argv[3], "w") as o:
    o.write("%.17g\n" % abs(vol))
with open(sys.argv[2], "w") as o:
    o.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n%d\n" % nv)
    o.writelines("%d %.17g %.17g %.17g\n" % ((i + 1,) + p)
                 for i, p in enumerate(xyz))
    o.write("$EndNodes\n$Elements\n%d\n" % len(tris))
    o.writelines("%d 2 2 1 1 %d %d %d\n" % (k + 1, a + 1, b + 1, c + 1)
                 for k, (a, b, c) in enumerate(tris))
    o.write("$EndElements\n")
PY
    ) || { echo "# $err" >"$log"; _peers_fail $fn "$name" "${err:-OFF conversion failed}"; exit 1; }

    cat >"$tmp/mesh.geo" <<EOF
// generated by peers.sh run_gmsh for $name (L = $len, feature angle $angle deg)
Merge "in.msh";
${PEERS_GMSH_PRE:-}
ClassifySurfaces{$angle * Pi / 180, 1, 1, Pi};
CreateGeometry;
Surface Loop(1) = Surface{:};
Volume(1) = {1};
Mesh.MeshSizeMax = $len;
Mesh.MeshSizeMin = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.Algorithm = 6;
Mesh.Algorithm3D = 1;
Mesh.Optimize = 1;
${PEERS_GMSH_EXTRA:-}
Mesh 3;
Save "out.mesh";
EOF
    {
        echo "# $PEERS_GMSH -nt 1 mesh.geo -   (input $in)"
        sed 's/^/# /' "$tmp/mesh.geo"
    } >"$log"
    _peers_run "$log" "$tmp" "$PEERS_GMSH" -nt 1 mesh.geo -
    rc=$?

    # Read the MEDIT file: section sizes (a keyword line, the count on the
    # next line, then the records) and the total volume of the tetrahedra.
    read -r nvert ntri ntet tetvol < <(awk '
        sec != "" && cnt == "" { cnt = $1 + 0; n[sec] = cnt; k = 0; next }
        sec != "" && k < cnt {
            k++
            if (sec == "Vertices") { x[k] = $1; y[k] = $2; z[k] = $3 }
            if (sec == "Tetrahedra") {
                a = $1; b = $2; c = $3; d = $4
                ux = x[b] - x[a]; uy = y[b] - y[a]; uz = z[b] - z[a]
                vx = x[c] - x[a]; vy = y[c] - y[a]; vz = z[c] - z[a]
                wx = x[d] - x[a]; wy = y[d] - y[a]; wz = z[d] - z[a]
                v = ux * (vy * wz - vz * wy) - uy * (vx * wz - vz * wx) + uz * (vx * wy - vy * wx)
                vol += (v < 0 ? -v : v) / 6
            }
            next
        }
        { sec = cnt = "" }
        $1 == "Vertices" || $1 == "Edges" || $1 == "Triangles" || $1 == "Tetrahedra" { sec = $1 }
        END { printf "%d %d %d %.17g\n", n["Vertices"], n["Triangles"], n["Tetrahedra"], vol }' \
        "$tmp/out.mesh" 2>/dev/null)

    if [[ $rc -eq 0 && ${nvert:-0} -gt 0 && ${ntri:-0} -gt 0 && ${ntet:-0} -gt 0 ]]; then
        # Geometry check against the volume enclosed by the input.
        vol0=$(cat "$tmp/in.vol")
        reldiff=$(awk -v v="$tetvol" -v v0="$vol0" 'BEGIN { printf "%.4f", (v0 > 0 ? (v - v0) / v0 : 1) }')
        echo "# volume check: input $vol0, mesh $tetvol, relative difference $reldiff" >>"$log"
        if awk -v r="$reldiff" -v t="$PEERS_VOLUME_TOL" 'BEGIN { exit !(t > 0 && (r < 0 ? -r : r) > t) }'; then
            warn=$(grep -m 1 'remain invalid' "$log" | sed 's/^Warning *: *//')
            msg=$(awk -v r="$reldiff" -v t="$PEERS_VOLUME_TOL" \
                'BEGIN { printf "%+.1f%% (tolerance %g%%)", 100 * r, 100 * t }')
            _peers_fail $fn "$name" "mesh volume differs from the input's by $msg${warn:+; gmsh: $warn}"
            exit 1
        fi
        mv -f -- "$tmp/out.mesh" "$outdir/$name.mesh" && exit 0
        rm -f -- "$outdir/$name.mesh"
        _peers_fail $fn "$name" "cannot write results to '$outdir'"
        exit 1
    fi

    # Failure: Gmsh's first error message, if any.
    msg=$(sed -n 's/^Error *: *//p' "$log" | grep -m 1 -vE '^-+$|error summary|warning')
    if [[ $rc -ne 0 ]]; then
        status=$(_peers_status gmsh $rc)
    else
        status="gmsh wrote no tetrahedra (${nvert:-0} vertices, ${ntri:-0} triangles)"
    fi
    msg=$(tr -s ' ' <<<"$status${msg:+: $msg}")
    _peers_fail $fn "$name" "${msg% }"
    exit 1
)
