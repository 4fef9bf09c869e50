#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# BM_contact_pile against LAMMPS on the same settled pile (bench/README.md, "Contact versus
# LAMMPS"): per round and size, edem on 1 and 2 threads (one edem_bench process: one
# settling), then LAMMPS on 1 MPI rank and on 2; prints every run's ns per particle per step
# and, at the end, the medians over the rounds and the ratios LAMMPS / edem.
#
#   bench/contact_vs_lammps.sh [build dir] [work dir] [rounds] ["sizes"]
#   defaults:                  build/bench  /tmp/contact_pile  3  "8000 32000"
#
# LAMMPS steps 16e6 / n steps after 200 untimed ones (2000 at n = 8000), edem as many as
# Google Benchmark takes for 2 s. Needs lmp, mpirun and python3.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-build/bench}
work=${2:-/tmp/contact_pile}
rounds=${3:-3}
sizes=${4:-"8000 32000"}
mkdir -p "$work"
for n in $sizes; do
  [ -f "$work/pile_$n.data" ] || "$build/bench/contact_pile_data" "$n" "$work"
done
results="$work/results.txt"
: >"$results"
lammps_ns() {  # log file, particles, steps: the second run's Loop time per particle-step
  python3 - "$@" <<'PY'
import re, sys
log, n, steps = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
text = open(log).read()
loops = re.findall(r"Loop time of ([0-9.eE+-]+)", text)
secs = {}
last = text.split("Loop time of")[-1]
for name in ("Pair", "Neigh", "Comm", "Modify"):
    m = re.search(r"^%s\s*\|\s*\S+\s*\|\s*(\S+)" % name, last, re.M)
    secs[name] = float(m.group(1)) if m else 0.0
builds = re.findall(r"Neighbor list builds = (\d+)", text)[-1]
print("%.2f pair %.2f neigh %.2f modify %.2f comm %.2f builds %s" % (
    float(loops[-1]) * 1e9 / (n * steps),
    *(secs[k] * 1e9 / (n * steps) for k in ("Pair", "Neigh", "Modify", "Comm")), builds))
PY
}
for r in $(seq "$rounds"); do
  for n in $sizes; do
    steps=$((16000000 / n))
    json="$work/edem_$n.json"
    "$build/bench/edem_bench" --benchmark_filter="BM_contact_pile_threads/$n/" \
      --benchmark_min_time=2 --benchmark_out="$json" --benchmark_out_format=json >/dev/null
    python3 - "$json" "$n" "$r" >>"$results" <<'PY'
import json, sys
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    print("round %s n %s edem_%dt %.2f touching_pairs_per_particle %.3f" % (
        sys.argv[3], sys.argv[2], int(b["threads"]), b["ns_per_particle"] * 1e9,
        b["touching_pairs_per_particle"]))
PY
    for np in 1 2; do
      log="$work/lammps_${n}_$np.log"
      if [ "$np" = 1 ]; then
        lmp -var vars "$work/pile_$n.vars.lmp" -var steps "$steps" \
          -in "$here/contact_pile.lmp" -log "$log" -screen none
      else
        mpirun --allow-run-as-root -np 2 lmp -var vars "$work/pile_$n.vars.lmp" \
          -var steps "$steps" -in "$here/contact_pile.lmp" -log "$log" -screen none
      fi
      echo "round $r n $n lammps_${np}p $(lammps_ns "$log" "$n" "$steps")" >>"$results"
    done
    tail -n 4 "$results"
  done
done
python3 - "$results" <<'PY'
import statistics, sys, collections
runs = collections.defaultdict(list)
for line in open(sys.argv[1]):
    w = line.split()
    runs[(int(w[3]), w[4])].append(float(w[5]))
print("\nmedians, ns per particle per step:")
for n in sorted({k[0] for k in runs}):
    med = {k[1]: statistics.median(v) for k, v in runs.items() if k[0] == n}
    print("n %d: %s" % (n, "  ".join("%s %.1f" % kv for kv in sorted(med.items()))))
    print("  LAMMPS / edem: 1 core %.2fx, 2 cores %.2fx" % (
        med["lammps_1p"] / med["edem_1t"], med["lammps_2p"] / med["edem_2t"]))
PY
