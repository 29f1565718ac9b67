#!/usr/bin/python3
"""PyTorch peer of codelevel's PPO minibatch update, full PPO iteration and TRPO step.

Same shapes, losses and optimiser settings as bench/ppo_update_bench.cpp and
bench/trpo_step_bench.cpp (Hopper-v2 ppo/trpo presets):
  policy  11 -> 64 -> 64 -> 3 (tanh), state-independent log_std (init 0), orthogonal init;
  value   11 -> 64 -> 64 -> 1 (tanh);
  PPO     clipped surrogate (eps 0.2) with per-minibatch advantage normalisation
          ((A - mean) / (std_unbiased + 1e-8)), entropy coefficient 0, Adam(lr 3e-4, eps 1e-5);
          value loss = masked MSE over not_done samples (value clipping off, as the Hopper
          preset), Adam(lr 2.5e-4, eps 1e-5); minibatch = 64 columns gathered from a 2048 batch;
  TRPO    full-batch normalised advantages, surrogate gradient, Fisher-vector product by double
          backprop of mean KL on int(0.1 * 2048) = 204 sampled states (damping 0.1), 10 CG
          iterations, step to KL 0.01, backtracking line search (<= 10 tries, ratio 0.1).
One thread (torch.set_num_threads(1)). Run with Debian's /usr/bin/python3 (python3-torch).
Prints one JSON object per measurement: {"name", "dtype", "us_median" (wall), "cpu_us_median"
(process CPU time, robust to a loaded machine), ...}.
"""
import argparse
import json
import math
import os
import statistics
import time

# One thread everywhere: torch's intra-op pool (set below) and OpenBLAS's own pthread pool.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")
import torch  # noqa: E402
from torch import nn

OBS, ACT, T, MB, EPOCHS, PARTS = 11, 3, 2048, 64, 10, 32
LOG2PI = math.log(2.0 * math.pi)


def mlp(out_dim, head_gain):
    net = nn.Sequential(nn.Linear(OBS, 64), nn.Tanh(), nn.Linear(64, 64), nn.Tanh(),
                        nn.Linear(64, out_dim))
    for layer, gain in ((net[0], math.sqrt(2)), (net[2], math.sqrt(2)), (net[4], head_gain)):
        nn.init.orthogonal_(layer.weight, gain)
        nn.init.zeros_(layer.bias)
    return net


class Policy(nn.Module):
    def __init__(self):
        super().__init__()
        self.mean = mlp(ACT, 0.01)
        self.log_std = nn.Parameter(torch.zeros(ACT))

    def log_prob(self, obs, actions):
        mu = self.mean(obs)
        z = (actions - mu) * torch.exp(-self.log_std)
        return -(0.5 * (z * z).sum(-1) + self.log_std.sum() + 0.5 * ACT * LOG2PI), mu

    def entropy(self):
        return self.log_std.sum() + 0.5 * ACT * (1.0 + LOG2PI)


class Setup:
    def __init__(self, dtype):
        torch.manual_seed(0)
        self.policy = Policy().to(dtype)
        self.value = mlp(1, 1.0).to(dtype)
        self.popt = torch.optim.Adam(self.policy.parameters(), lr=3e-4, eps=1e-5)
        self.vopt = torch.optim.Adam(self.value.parameters(), lr=2.5e-4, eps=1e-5)
        self.obs = torch.randn(T, OBS, dtype=dtype)
        with torch.no_grad():
            mu = self.policy.mean(self.obs)
            self.actions = mu + torch.randn(T, ACT, dtype=dtype)
            self.old_log_probs, _ = self.policy.log_prob(self.obs, self.actions)
            self.values = self.value(self.obs).squeeze(-1)
        self.advantages = torch.randn(T, dtype=dtype)
        self.targets = self.values + self.advantages
        self.not_done = torch.ones(T, dtype=dtype)
        self.not_done[96::97] = 0.0
        self.clip = 0.2

    def value_step(self, idx):
        v = self.value(self.obs[idx]).squeeze(-1)
        mask = self.not_done[idx]
        loss = (((v - self.targets[idx]) ** 2) * mask).sum() / mask.sum()
        self.vopt.zero_grad(set_to_none=True)
        loss.backward()
        self.vopt.step()
        return loss

    def policy_step(self, idx):
        adv = self.advantages[idx]
        adv = (adv - adv.mean()) / (adv.std() + 1e-8)
        logp, _ = self.policy.log_prob(self.obs[idx], self.actions[idx])
        ratio = torch.exp(logp - self.old_log_probs[idx])
        surr = torch.min(ratio * adv, torch.clamp(ratio, 1 - self.clip, 1 + self.clip) * adv)
        loss = -surr.mean() - 0.0 * self.policy.entropy()
        self.popt.zero_grad(set_to_none=True)
        loss.backward()
        self.popt.step()
        return loss

    def minibatch_update(self, idx):
        self.value_step(idx)
        return self.policy_step(idx)

    def ppo_iteration(self):
        for _ in range(EPOCHS):
            perm = torch.randperm(T)
            for j in range(PARTS):
                self.value_step(perm[j * MB:(j + 1) * MB])
        for _ in range(EPOCHS):
            perm = torch.randperm(T)
            for j in range(PARTS):
                self.policy_step(perm[j * MB:(j + 1) * MB])


def flat_grad(y, params, **kw):
    return torch.cat([g.reshape(-1) for g in torch.autograd.grad(y, params, **kw)])


def trpo_step(policy, obs, actions, old_log_probs, advantages, max_kl=0.01, damping=0.1,
              cg_iters=10, max_backtrack=10, fisher_frac=0.1):
    params = list(policy.parameters())
    n = obs.shape[0]
    adv = (advantages - advantages.mean()) / (advantages.std() + 1e-8)
    logp, _ = policy.log_prob(obs, actions)
    surr = (torch.exp(logp - old_log_probs) * adv).mean()
    g = flat_grad(surr, params)
    s0 = surr.item()
    # Fisher-vector product: Hessian of mean KL(stopgrad(pi) || pi) on a subsample.
    m = int(fisher_frac * n)
    sel = torch.randperm(n)[:m]
    sub = obs[sel]
    mu = policy.mean(sub)
    log_std = policy.log_std
    mu0, ls0 = mu.detach(), log_std.detach()
    kl = (log_std - ls0 + (torch.exp(2 * ls0) + (mu0 - mu) ** 2) / (2 * torch.exp(2 * log_std))
          - 0.5).sum(-1).mean()
    grad_kl = flat_grad(kl, params, create_graph=True)

    def fvp(v):
        return flat_grad(grad_kl @ v, params, retain_graph=True) + damping * v

    x = torch.zeros_like(g)
    r = g.clone()
    p = g.clone()
    rr = r @ r
    for _ in range(cg_iters):
        ap = fvp(p)
        alpha = rr / (p @ ap)
        x += alpha * p
        r -= alpha * ap
        rr_new = r @ r
        p = r + (rr_new / rr) * p
        rr = rr_new
    shs = x @ fvp(x)
    beta = torch.sqrt(2 * max_kl / shs)
    full = beta * x
    expected = (g @ full).item()
    theta0 = torch.nn.utils.parameters_to_vector(params).detach().clone()
    with torch.no_grad():
        mean0 = policy.mean(obs)
        tries = 0
        for i in range(max_backtrack):
            scale = 2.0 ** -i
            torch.nn.utils.vector_to_parameters(theta0 + scale * full, params)
            tries += 1
            logp_new, mean_new = policy.log_prob(obs, actions)
            s_new = (torch.exp(logp_new - old_log_probs) * adv).mean().item()
            ls = policy.log_std
            kl_full = (ls - ls0 + (torch.exp(2 * ls0) + (mean0 - mean_new) ** 2)
                       / (2 * torch.exp(2 * ls)) - 0.5).sum(-1).mean().item()
            improve = s_new - s0 if (s_new > s0 and kl_full <= max_kl) else -math.inf
            if improve / (expected * scale) > 0.1 and improve > 0:
                return i, tries
        torch.nn.utils.vector_to_parameters(theta0, params)
        return -1, tries


def measure(fn, inner, reps, warmup):
    """Median-ready lists of wall and process-CPU microseconds per call."""
    for _ in range(warmup):
        fn()
    wall, cpu = [], []
    for _ in range(reps):
        w0, c0 = time.perf_counter(), time.process_time()
        for _ in range(inner):
            fn()
        cpu.append((time.process_time() - c0) / inner * 1e6)
        wall.append((time.perf_counter() - w0) / inner * 1e6)
    return wall, cpu


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dtype", choices=["float64", "float32"], default="float64")
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--only", default="", help="comma list: ppo_minibatch,ppo_iteration,trpo")
    args = ap.parse_args()
    torch.set_num_threads(1)
    dtype = getattr(torch, args.dtype)
    only = set(filter(None, args.only.split(",")))
    s = Setup(dtype)
    results = []
    if not only or "ppo_minibatch" in only:
        parts = [torch.randperm(T)[:MB] for _ in range(PARTS)]
        k = [0]

        def one():
            s.minibatch_update(parts[k[0] % PARTS])
            k[0] += 1

        results.append(("ppo_minibatch_update", measure(one, 500, args.reps, 100), {}))
    if not only or "ppo_iteration" in only:
        results.append(("ppo_iteration", measure(s.ppo_iteration, 1, args.reps, 1), {}))
    if not only or "trpo" in only:
        s2 = Setup(dtype)
        theta0 = torch.nn.utils.parameters_to_vector(s2.policy.parameters()).detach().clone()
        info = {"tries": []}

        def step():
            with torch.no_grad():
                torch.nn.utils.vector_to_parameters(theta0, s2.policy.parameters())
            _, tries = trpo_step(s2.policy, s2.obs, s2.actions, s2.old_log_probs, s2.advantages)
            info["tries"].append(tries)

        results.append(("trpo_step", measure(step, 5, args.reps, 2), info))
    for name, (wall, cpu), extra in results:
        row = {"name": name, "dtype": args.dtype, "us_median": statistics.median(wall),
               "cpu_us_median": statistics.median(cpu), "us_all": wall, "cpu_us_all": cpu,
               "torch": torch.__version__, "threads": torch.get_num_threads()}
        if "tries" in extra:
            row["line_search_tries_mean"] = sum(extra["tries"]) / len(extra["tries"])
        print(json.dumps(row), flush=True)


if __name__ == "__main__":
    main()
