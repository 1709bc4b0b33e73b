#!/usr/bin/env bash
# Side-by-side benchmark of rasp-dem and LIGGGHTS 3.8.0 on the same scenes (issue 7); docs/performance.md.
# Usage: bench/liggghts.sh [--repeats N] [--threads "1 2"] [--scenes "a20k a40k b40k c10k c160k"] [--dual-rasp]
#                          [--steps-scale F]   (F < 1: fewer steps, for trying the harness only)
#                          [--reuse]   (after an interruption: reuse the complete run folders)
#                          [--no-side-by-side]   (skip the two concurrent one-thread runs of ours per repeat)
#                          [--suffix NAME]   (the report is bench/results/DATE/liggghts-report-NAME.md)
# One command: installs LIGGGHTS (Debian package liggghts) and the other packages if missing, builds
# build/sandbox if needed, makes the beds once (bench/make_beds.sh, cached in bench/cache/), then for each
# scene and thread count runs ours, LIGGGHTS, ours, ... and writes the report to bench/results/DATE/
# (DATE: the run's UTC date; liggghts-report.md, or -2, -3 ... if taken) and, with report.json (every
# run), to out/bench/liggghts/.
# With the beds cached the default took 17 min on the 2-core VM under load (the first time add ~15 min
# for the beds); --dual-rasp adds the two Dual-Rasp runs (~4 min idle) and, once, the settling of their bed.
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=3 threads="1 2" scenes="a20k a40k b40k c10k c160k" dual="" scale=1 reuse="" sbs="" suffix=""
while [ $# -gt 0 ]; do
  case $1 in
    --repeats) repeats=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    --scenes) scenes=$2; shift 2 ;;
    --dual-rasp) dual=--dual-rasp; shift ;;
    --steps-scale) scale=$2; shift 2 ;;
    --reuse) reuse=--reuse; shift ;;
    --no-side-by-side) sbs=--no-side-by-side; shift ;;
    --suffix) suffix=$2; shift 2 ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    *) echo "bench/liggghts.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
need=()
for p in liggghts python3-numpy time; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
done
if [ ${#need[@]} -gt 0 ]; then
  echo "[bench] installing: ${need[*]}" >&2
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get -o DPkg::Lock::Timeout=600 update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends "${need[@]}"
fi
command -v liggghts >/dev/null || { echo "[bench] liggghts is not on PATH after installing the Debian package 'liggghts'" >&2; exit 1; }
command -v mpirun >/dev/null || [ "$threads" = 1 ] || { echo "[bench] mpirun is missing (openmpi-bin): needed for LIGGGHTS on 2 ranks" >&2; exit 1; }
[ -x build/sandbox ] || { tools/setup_deps.sh; tools/build.sh build Release; }
beds=()
for s in $scenes; do
  case $s in a20k) beds+=(20k) ;; a40k) beds+=(40k) ;; b40k) beds+=(cutters) ;; c10k) beds+=(10k) ;; c160k) beds+=(160k) ;; esac
done
[ ${#beds[@]} -eq 0 ] || bench/make_beds.sh "${beds[@]}"
exec /usr/bin/python3 bench/liggghts/harness.py --repeats "$repeats" --threads "$threads" --scenes "$scenes" \
  --steps-scale "$scale" --suffix "$suffix" $dual $reuse $sbs
