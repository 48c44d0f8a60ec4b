#!/usr/bin/env bash
# PySPH against hefp, side by side, in one go: the 2D Sedov blast and the planar
# Taylor bar of PySPH's own examples, at matched particle counts and end times.
#
#   bench/peer/run.sh [--quick] [--threads "1 2"] [--cases "sedov taylor"] [--no-pysph] [--no-hefp]
#
#   --quick        shorter end times (Sedov t = 0.02 instead of 0.1, Taylor bar
#                  t = 5 us instead of 25 us), for both codes
#   --threads L    thread counts to run, default "1 2" (PySPH: OpenMP with
#                  OMP_NUM_THREADS for more than one; hefp: RAYON_NUM_THREADS)
#   --cases L      problems to run, default "sedov taylor"
#   --no-pysph / --no-hefp   skip one side
#
# Environment:
#   PEER_VENV   the virtual environment (default bench/peer/.venv), made and
#               filled from requirements.txt when missing
#   PEER_WORK   outputs, logs, results.jsonl and PySPH's kernel cache
#               (default bench/peer/.work)
#   PEER_NICE   a prefix for every heavy command, e.g. "nice -n 19"
#   PYTHON      the interpreter that makes the venv (default python3; 3.11 tested)
#   HEFP        the hefp binary (default target/release/hefp; not built here)
#   HEFP_SEDOV_TOML, HEFP_TAYLOR_TOML   hefp's scenarios (default
#               bench/peer/sedov.toml and bench/peer/taylor_bar.toml)
#   SEDOV_E, SEDOV_RHO0, SEDOV_GAMMA, SEDOV_CENTER="x y"   the exact solution's
#               parameters for the error (default 1, 1, 5/3, "0 0": PySPH's case)
#   TAYLOR_MATERIAL, TAYLOR_HALF   hefp's bar: keep one 'material [-]' value;
#               a half-bar run's symmetry plane x (see taylor_shape.py)
#
# PySPH compiles each example's equations on first use and caches the result
# under $HOME/.pysph; here HOME is pointed at $PEER_WORK/home for PySPH, so the
# user's cache is left alone. Each example and thread count is run twice: once
# with an empty cache, stopped after one step (its set-up time includes the
# compilation), then with the warm cache to the end time (the timed run).
# compile s = set-up (cold) - set-up (warm). run s is PySPH's "Run took" (the
# time-stepping loop); particle-steps/s = particles x steps / run s.
set -euo pipefail

QUICK=0
THREADS="1 2"
CASES="sedov taylor"
DO_PYSPH=1
DO_HEFP=1
while [ $# -gt 0 ]; do
    case "$1" in
        --quick) QUICK=1 ;;
        --threads) THREADS="$2"; shift ;;
        --threads=*) THREADS="${1#*=}" ;;
        --cases) CASES="$2"; shift ;;
        --cases=*) CASES="${1#*=}" ;;
        --no-pysph) DO_PYSPH=0 ;;
        --no-hefp) DO_HEFP=0 ;;
        -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
        *) echo "run.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
    esac
    shift
done

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
REPO="$(cd "$HERE/../.." && pwd)"
VENV="${PEER_VENV:-$HERE/.venv}"
WORK="${PEER_WORK:-$HERE/.work}"
PYTHON="${PYTHON:-python3}"
HEFP="${HEFP:-$REPO/target/release/hefp}"
read -r -a NICE <<< "${PEER_NICE:-}"
RESULTS="$WORK/results.jsonl"

if [ "$QUICK" = 1 ]; then
    SEDOV_TF=0.02; TAYLOR_TF=5e-6
else
    SEDOV_TF=0.1; TAYLOR_TF=2.5e-5   # the examples' own tf
fi

wants() { [[ " $CASES " == *" $1 "* ]]; }
log() { printf '[run.sh %s] %s\n' "$(date +%T)" "$*" >&2; }
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", b - a }'; }

mkdir -p "$WORK"
: > "$RESULTS"

# ---------------------------------------------------------------------------
# The virtual environment
# ---------------------------------------------------------------------------
setup_venv() {
    local t0 t1
    if [ ! -x "$VENV/bin/python" ]; then
        log "making the virtual environment $VENV"
        "$PYTHON" -m venv "$VENV"
    fi
    t0=$(now)
    # Three steps, each against the pins of the one before (PySPH's setup.py
    # cythonizes while pip reads its metadata, so cyarray must already be
    # installed): the build tools; cyarray, compyle and the other run-time
    # dependencies; PySPH (a few minutes of compiling on two cores, the first
    # time). pip's output goes to $WORK/pip.log.
    local pins tools deps pysph
    pins=$(grep -E '^[A-Za-z]' "$HERE/requirements.txt" | sed 's/[[:space:]]*#.*//')
    tools=$(grep -E '^(setuptools|wheel|Cython|numpy)==' <<< "$pins")
    pysph=$(grep -E '^PySPH==' <<< "$pins")
    deps=$(grep -vE '^(setuptools|wheel|Cython|numpy|PySPH)==' <<< "$pins")
    : > "$WORK/pip.log"
    local step
    for step in "$tools" "$deps" "$pysph"; do
        # shellcheck disable=SC2086
        if ! "${NICE[@]}" "$VENV/bin/python" -m pip install --no-build-isolation $step >> "$WORK/pip.log" 2>&1; then
            tail -30 "$WORK/pip.log" >&2
            log "pip install failed (full output: $WORK/pip.log)"
            return 1
        fi
    done
    t1=$(now)
    log "pip install took $(elapsed "$t0" "$t1") s"
    elapsed "$t0" "$t1" > "$WORK/install_seconds"
}

# ---------------------------------------------------------------------------
# PySPH
# ---------------------------------------------------------------------------
PYHOME="$WORK/home"

pysph_example() {  # CASE MODULE TF THREADS
    local case=$1 mod=$2 tf=$3 th=$4
    local tag="pysph-$case-$th" omp=() t0 t1
    if [ "$th" -gt 1 ]; then omp=(--openmp); fi
    mkdir -p "$PYHOME"
    rm -rf "$PYHOME/.pysph" "$PYHOME/.compyle" "$WORK/$tag-cold" "$WORK/$tag"

    log "PySPH $case, $th thread(s): compiling (empty cache, one step)"
    HOME="$PYHOME" OMP_NUM_THREADS="$th" "${NICE[@]}" "$VENV/bin/python" -m "$mod" "${omp[@]}" \
        -d "$WORK/$tag-cold" --max-steps 1 --pfreq 1000000000 > "$WORK/$tag-cold.log" 2>&1 \
        || { log "PySPH $case failed, see $WORK/$tag-cold.log"; tail -20 "$WORK/$tag-cold.log" >&2; return 1; }

    log "PySPH $case, $th thread(s): timed run to t = $tf (warm cache)"
    t0=$(now)
    HOME="$PYHOME" OMP_NUM_THREADS="$th" "${NICE[@]}" "$VENV/bin/python" -m "$mod" "${omp[@]}" \
        -d "$WORK/$tag" --tf "$tf" --pfreq 1000000000 > "$WORK/$tag.log" 2>&1 \
        || { log "PySPH $case failed, see $WORK/$tag.log"; tail -20 "$WORK/$tag.log" >&2; return 1; }
    t1=$(now)
    "$VENV/bin/python" "$HERE/peer.py" pysph-record "$case" "$th" "$WORK/$tag-cold.log" "$WORK/$tag.log" \
        "$WORK/$tag" "$(elapsed "$t0" "$t1")" >> "$RESULTS"
    tail -1 "$RESULTS" >&2
}

run_pysph() {
    local th
    for th in $THREADS; do
        if wants sedov; then pysph_example sedov pysph.examples.gas_dynamics.sedov "$SEDOV_TF" "$th"; fi
        if wants taylor; then pysph_example taylor pysph.examples.solid_mech.taylor_bar "$TAYLOR_TF" "$th"; fi
    done
}

# ---------------------------------------------------------------------------
# hefp -- PLACEHOLDERS until bench/peer/sedov.toml and bench/peer/taylor_bar.toml
# exist (written on the hefp side to match NOTES.md). Each runs hefp on its
# scenario (with --quick: a copy with the shorter end time), then reads
# RUN/manifest.json (steps, particles, wall seconds) and the last RUN/output/*.vtp.
# ---------------------------------------------------------------------------
hefp_case() {  # CASE TOML TF THREADS
    local case=$1 toml=$2 tf=$3 th=$4
    local out="$WORK/hefp-$case-$th" rundir
    if [ ! -f "$toml" ]; then
        log "hefp $case: $toml does not exist yet -- skipped (placeholder)"
        return 0
    fi
    if [ ! -x "$HEFP" ]; then
        log "hefp $case: no binary at $HEFP (cargo build --release) -- skipped"
        return 0
    fi
    if [ "$QUICK" = 1 ]; then
        "$VENV/bin/python" "$HERE/peer.py" quick-toml "$toml" "$WORK/$case-quick.toml" "$tf"
        toml="$WORK/$case-quick.toml"
    fi
    rm -rf "$out"
    log "hefp $case, $th thread(s): $HEFP run $toml"
    RAYON_NUM_THREADS="$th" "${NICE[@]}" "$HEFP" run "$toml" --out "$out" --quiet > "$out.log" 2>&1 \
        || { log "hefp $case failed, see $out.log"; tail -20 "$out.log" >&2; return 1; }
    rundir="$(find "$out" -mindepth 1 -maxdepth 1 -type d | head -1)"
    "$VENV/bin/python" "$HERE/peer.py" hefp-record "$case" "$th" "$rundir" >> "$RESULTS"
    tail -1 "$RESULTS" >&2
}

run_hefp_sedov() {  # THREADS
    hefp_case sedov "${HEFP_SEDOV_TOML:-$HERE/sedov.toml}" "$SEDOV_TF" "$1"
}

run_hefp_taylor() {  # THREADS
    hefp_case taylor "${HEFP_TAYLOR_TOML:-$HERE/taylor_bar.toml}" "$TAYLOR_TF" "$1"
}

run_hefp() {
    local th
    for th in $THREADS; do
        if wants sedov; then run_hefp_sedov "$th"; fi
        if wants taylor; then run_hefp_taylor "$th"; fi
    done
}

# ---------------------------------------------------------------------------
setup_venv
if [ "$DO_PYSPH" = 1 ]; then run_pysph; fi
if [ "$DO_HEFP" = 1 ]; then run_hefp; fi

echo
echo "## PySPH 1.0b2 vs hefp$( [ "$QUICK" = 1 ] && echo ' (--quick)')"
echo
echo "Machine: $(nproc) cores, $(uname -m); load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)."
echo "PySPH install (pip, this run): $(cat "$WORK/install_seconds") s."
"$VENV/bin/python" "$HERE/peer.py" table "$RESULTS"
