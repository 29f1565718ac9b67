#!/usr/bin/python3
"""Runs codelevel's PPO/TRPO micro-benchmarks and the PyTorch peer (float64 and float32) on
this machine and prints the time per operation of each and the ratio peer / ours.

usage: /usr/bin/python3 bench/peers/compare.py --bench BUILD/bench/codelevel_bench [--reps 3]
(or `codelevel bench peer`). Ours: Google Benchmark medians of --reps repetitions; peer:
median of --reps timed blocks. Both wall-clock and CPU time are reported (CPU time is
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
        if b.get("aggregate_name") == "median":
            u = TO_US[b["time_unit"]]
            res[b["run_name"]] = (b["real_time"] * u, b["cpu_time"] * u)
    return res, data.get("context", {})


def run_peer(dtype, reps):
    out = subprocess.run(["/usr/bin/python3", os.path.join(HERE, "torch_peer.py"),
                          f"--dtype={dtype}", f"--reps={reps}"], check=True,
                         capture_output=True, text=True).stdout
    rows = [json.loads(line) for line in out.splitlines() if line.startswith("{")]
    return {r["name"]: r for r in rows}


def main():
    ap = argparse.ArgumentParser(description="codelevel vs PyTorch peer")
    ap.add_argument("--bench", required=True, help="path of the codelevel_bench binary")
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--json", default="", help="also write the table as JSON to this file")
    args = ap.parse_args()
    ours, ctx = run_ours(args.bench, args.reps)
    peer64 = run_peer("float64", args.reps)
    peer32 = run_peer("float32", args.reps)
    torch_version = next(iter(peer64.values()))["torch"]
    ours_dtype = ctx.get("precision", "float64")
    tag = "f32" if ours_dtype == "float32" else "f64"
    print(f"BLAS behind torch (libblas.so.3 alternative): {blas_in_use()}; torch {torch_version},"
          f" 1 thread; ours: codelevel_bench, {ours_dtype} (host {ctx.get('host_name', '?')},"
          f" load {ctx.get('load_avg', '?')}); like for like = torch {ours_dtype}")
    table = []
    for clock, key, idx in (("wall", "us_median", 0), ("cpu", "cpu_us_median", 1)):
        print(f"\n[{clock} time, median of {args.reps}]")
        print(f"{'operation':<22} {'ours ' + tag + ' us':>12} {'torch f64 us':>13}"
              f" {'torch f32 us':>13} {'f64 ratio':>10} {'f32 ratio':>10}")
        for name, bm in OURS.items():
            o = ours[bm][idx]
            p64 = peer64[name][key]
            p32 = peer32[name][key]
            print(f"{name:<22} {o:12.1f} {p64:13.1f} {p32:13.1f} {p64 / o:9.1f}x {p32 / o:9.1f}x")
            table.append({"clock": clock, "name": name, "ours_dtype": ours_dtype, "ours_us": o,
                          "torch_f64_us": p64, "torch_f32_us": p32, "ratio_f64": p64 / o,
                          "ratio_f32": p32 / o})
    if "trpo_step" in peer64 and "line_search_tries_mean" in peer64["trpo_step"]:
        print(f"(torch TRPO line-search tries per step: f64 "
              f"{peer64['trpo_step']['line_search_tries_mean']:.2f}, f32 "
              f"{peer32['trpo_step']['line_search_tries_mean']:.2f})")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump({"blas": blas_in_use(), "torch": torch_version, "rows": table}, fh, indent=1)


if __name__ == "__main__":
    main()
