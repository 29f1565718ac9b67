#!/usr/bin/python3
"""Runs codelevel's PPO/TRPO micro-benchmarks and its peers (float32 and float64) on this machine
and prints the time per operation of each and the ratio peer / ours. The peers: libtorch
(codelevel_libtorch_peer, libtorch_peer.cpp) and Python PyTorch (torch_peer.py).

usage: /usr/bin/python3 bench/peers/compare.py --bench BUILD/bench/codelevel_bench
         [--libtorch BUILD/bench/peers/codelevel_libtorch_peer] [--python /usr/bin/python3]
         [--reps 3]
(or `codelevel bench peer`, which finds the peers and passes the installed ones). Ours: Google
Benchmark medians of --reps repetitions; peers: median of --reps timed blocks. Both wall-clock and CPU time are reported (CPU time is
the robust one on a loaded machine). Both single-threaded, same shapes and losses (see
torch_peer.py). Our network precision is read from codelevel_bench's context ("precision":
float32 by default, float64 with -DCODELEVEL_PRECISION=float64); torch in the same dtype is the
like-for-like peer, the other dtype is printed beside it.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
OURS = {
    "ppo_minibatch_update": "BM_PpoMinibatchUpdate",
    "ppo_iteration": "BM_PpoIteration",
    "trpo_step": "BM_TrpoStep",
}
TO_US = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}


def blas_in_use():
    try:
        out = subprocess.run(["update-alternatives", "--query", "libblas.so.3-x86_64-linux-gnu"],
                             capture_output=True, text=True).stdout
        for line in out.splitlines():
            if line.startswith("Value:"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown"


def run_ours(bench, reps):
    with tempfile.NamedTemporaryFile(suffix=".json", delete=False) as f:
        path = f.name
    flt = "^(" + "|".join(OURS.values()) + ")$"
    subprocess.run([bench, f"--benchmark_filter={flt}", f"--benchmark_repetitions={reps}",
                    "--benchmark_report_aggregates_only=true", f"--benchmark_out={path}",
                    "--benchmark_out_format=json"], check=True, stdout=sys.stderr)
    with open(path) as fh:
        data = json.load(fh)
    os.unlink(path)
    res = {}
    for b in data["benchmarks"]:
        # The median of --reps repetitions; with --reps 1 there are no aggregates: the one run.
        if b.get("aggregate_name") == "median" or (reps == 1 and b.get("run_type") == "iteration"):
            u = TO_US[b["time_unit"]]
            res[b["run_name"]] = (b["real_time"] * u, b["cpu_time"] * u)
    return res, data.get("context", {})


# The peers, in the order printed: (key, label, Debian package that provides it).
PEERS = (("libtorch", "libtorch", "libtorch-dev"), ("python", "torch-py", "python3-torch"))


def run_peer(command, dtype, reps):
    # One thread: torch's intra-op pool (each peer sets it) and OpenBLAS's/OpenMP's own pools,
    # which read these variables when the library loads.
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1")
    out = subprocess.run(command + [f"--dtype={dtype}", f"--reps={reps}"], check=True,
                         capture_output=True, text=True, env=env).stdout
    rows = [json.loads(line) for line in out.splitlines() if line.startswith("{")]
    return {r["name"]: r for r in rows}


def main():
    ap = argparse.ArgumentParser(description="codelevel vs its libtorch and PyTorch peers")
    ap.add_argument("--bench", required=True, help="path of the codelevel_bench binary")
    ap.add_argument("--libtorch", default="",
                    help="path of codelevel_libtorch_peer (empty: not installed)")
    ap.add_argument("--python", default="",
                    help="Python interpreter with torch for torch_peer.py (empty: not installed)")
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--json", default="", help="also write the table as JSON to this file")
    args = ap.parse_args()
    commands = {"libtorch": [args.libtorch] if args.libtorch else None,
                "python": [args.python, os.path.join(HERE, "torch_peer.py")] if args.python
                else None}
    present = [p for p in PEERS if commands[p[0]]]
    if not present:
        sys.exit("no peer given (--libtorch, --python)")
    ours, ctx = run_ours(args.bench, args.reps)
    ours_dtype = ctx.get("precision", "float64")
    other_dtype = "float64" if ours_dtype == "float32" else "float32"
    dtypes = (ours_dtype, other_dtype)
    short = {"float32": "f32", "float64": "f64"}
    results = {}
    for key, _, _ in present:
        for dtype in dtypes:
            results[(key, dtype)] = run_peer(commands[key], dtype, args.reps)
    versions = {key: next(iter(results[(key, ours_dtype)].values()))["torch"]
                for key, _, _ in present}
    print(f"ours: codelevel_bench, {ours_dtype} (host {ctx.get('host_name', '?')}, load "
          f"{ctx.get('load_avg', '?')}); 1 thread everywhere; like for like = the peers in "
          f"{ours_dtype}; ratio = peer time / ours")
    for key, label, package in PEERS:
        if commands[key]:
            print(f"peer {label}: torch {versions[key]}")
        else:
            print(f"peer {label}: not installed (Debian {package}; scripts/install-peers.sh), "
                  f"skipped")
    if present:
        print(f"BLAS behind torch (libblas.so.3 alternative): {blas_in_use()}")
    table = []
    for clock, key, idx in (("wall", "us_median", 0), ("cpu", "cpu_us_median", 1)):
        print(f"\n[{clock} time, median of {args.reps}; microseconds]")
        header = f"{'operation':<22} {'ours ' + short[ours_dtype]:>10}"
        for _, label, _ in present:
            for dtype in dtypes:
                header += f" {label + ' ' + short[dtype]:>13} {'ratio':>7}"
        print(header)
        for name, bm in OURS.items():
            o = ours[bm][idx]
            line = f"{name:<22} {o:10.1f}"
            row = {"clock": clock, "name": name, "ours_dtype": ours_dtype, "ours_us": o}
            for peer, label, _ in present:
                for dtype in dtypes:
                    t = results[(peer, dtype)][name][key]
                    line += f" {t:13.1f} {t / o:6.1f}x"
                    row[f"{peer}_{short[dtype]}_us"] = t
                    row[f"ratio_{peer}_{short[dtype]}"] = t / o
            print(line)
            table.append(row)
    for peer, label, _ in present:
        tries = [results[(peer, d)]["trpo_step"].get("line_search_tries_mean") for d in dtypes]
        if None not in tries:
            print(f"({label} TRPO line-search tries per step: {short[dtypes[0]]} {tries[0]:.2f}, "
                  f"{short[dtypes[1]]} {tries[1]:.2f})")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump({"blas": blas_in_use(), "torch": versions, "rows": table}, fh, indent=1)


if __name__ == "__main__":
    main()
