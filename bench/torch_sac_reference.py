#!/usr/bin/env python3
"""PyTorch reference for the SAC update measured by bench_sac (issue 4).

The same update as treward::rl::Sac::update, written the way Stable-Baselines3 / CleanRL write
it, with the usual PyTorch economies (targets under no_grad, the critics frozen during the
actor loss so their weight gradients are not computed, as Spinning Up does):

  * actor: obs -> 256 -> 256 -> (mean, log_std), ReLU, log_std clamped to [-20, 2],
    tanh-squashed Gaussian, log-prob with the tanh correction 2*(log2 - u - softplus(-2u));
  * twin critics Q1, Q2: (obs, act) -> 256 -> 256 -> 1, with target copies (Polyak tau=0.005);
  * critic loss 0.5 * sum_k MSE(Q_k(s,a), r + gamma (1-d) (min_k Qt_k(s',a') - alpha logp'));
  * actor loss mean(alpha logp - min_k Q_k(s, a_pi)); alpha loss -log_alpha mean(logp + H_target)
    (H_target = -act_dim), log_alpha optimised by Adam;
  * Adam lr 3e-4, eps 1e-8, one gradient step each per update, then Polyak.

Batches are sampled uniformly from a replay buffer of random transitions held in torch tensors.
Prints human-readable lines and, as its LAST line, one JSON object:
  {"bench":"sac_torch","torch_updates_per_s_1t":..,"torch_updates_per_s_2t":..,...}

Run with Debian's python: /usr/bin/python3 bench/torch_sac_reference.py [--seconds S]
For the OpenBLAS baseline, run it with OPENBLAS_CORETYPE and OPENBLAS_L2_SIZE unset so that
OpenBLAS picks its kernel for this CPU (the kernel used is printed).
"""
import argparse
import ctypes
import ctypes.util
import json
import math
import os
import statistics
import time

import torch
import torch.nn as nn
import torch.nn.functional as F


def mlp(sizes):
    layers = []
    for i in range(len(sizes) - 1):
        layers.append(nn.Linear(sizes[i], sizes[i + 1]))
        if i + 2 < len(sizes):
            layers.append(nn.ReLU())
    return nn.Sequential(*layers)


class SacTorch:
    def __init__(self, obs_dim, act_dim, hidden=(256, 256), lr=3e-4, gamma=0.99, tau=0.005,
                 log_std_min=-20.0, log_std_max=2.0, init_alpha=1.0):
        self.act_dim = act_dim
        self.gamma, self.tau = gamma, tau
        self.log_std_min, self.log_std_max = log_std_min, log_std_max
        self.actor = mlp([obs_dim, *hidden, 2 * act_dim])
        self.q1 = mlp([obs_dim + act_dim, *hidden, 1])
        self.q2 = mlp([obs_dim + act_dim, *hidden, 1])
        self.q1_t = mlp([obs_dim + act_dim, *hidden, 1])
        self.q2_t = mlp([obs_dim + act_dim, *hidden, 1])
        self.q1_t.load_state_dict(self.q1.state_dict())
        self.q2_t.load_state_dict(self.q2.state_dict())
        for p in list(self.q1_t.parameters()) + list(self.q2_t.parameters()):
            p.requires_grad_(False)
        self.critic_params = list(self.q1.parameters()) + list(self.q2.parameters())
        self.target_params = list(self.q1_t.parameters()) + list(self.q2_t.parameters())
        self.actor_opt = torch.optim.Adam(self.actor.parameters(), lr=lr, eps=1e-8)
        self.critic_opt = torch.optim.Adam(self.critic_params, lr=lr, eps=1e-8)
        self.log_alpha = torch.tensor([math.log(init_alpha)], requires_grad=True)
        self.alpha_opt = torch.optim.Adam([self.log_alpha], lr=lr, eps=1e-8)
        self.target_entropy = -float(act_dim)
        self.log2 = math.log(2.0)

    def policy(self, obs):
        out = self.actor(obs)
        mean, log_std = out[:, :self.act_dim], out[:, self.act_dim:]
        log_std = torch.clamp(log_std, self.log_std_min, self.log_std_max)
        std = log_std.exp()
        eps = torch.randn_like(mean)
        u = mean + std * eps
        a = torch.tanh(u)
        logp = (-0.5 * eps.pow(2) - log_std - 0.5 * math.log(2 * math.pi)).sum(1)
        logp = logp - (2.0 * (self.log2 - u - F.softplus(-2.0 * u))).sum(1)
        return a, logp

    def update(self, obs, act, rew, next_obs, done):
        alpha = self.log_alpha.detach().exp()
        # critic step
        with torch.no_grad():
            next_a, next_logp = self.policy(next_obs)
            xn = torch.cat([next_obs, next_a], 1)
            qn = torch.min(self.q1_t(xn), self.q2_t(xn)).squeeze(1) - alpha * next_logp
            y = rew + self.gamma * (1.0 - done) * qn
        x = torch.cat([obs, act], 1)
        q1, q2 = self.q1(x).squeeze(1), self.q2(x).squeeze(1)
        critic_loss = 0.5 * (F.mse_loss(q1, y) + F.mse_loss(q2, y))
        self.critic_opt.zero_grad(set_to_none=True)
        critic_loss.backward()
        self.critic_opt.step()
        # actor step (critics frozen: no weight gradients for them)
        for p in self.critic_params:
            p.requires_grad_(False)
        a_pi, logp = self.policy(obs)
        xp = torch.cat([obs, a_pi], 1)
        q_pi = torch.min(self.q1(xp), self.q2(xp)).squeeze(1)
        actor_loss = (alpha * logp - q_pi).mean()
        self.actor_opt.zero_grad(set_to_none=True)
        actor_loss.backward()
        self.actor_opt.step()
        for p in self.critic_params:
            p.requires_grad_(True)
        # alpha step (log-prob of the pre-update actor, as SB3)
        alpha_loss = -(self.log_alpha * (logp.detach() + self.target_entropy)).mean()
        self.alpha_opt.zero_grad(set_to_none=True)
        alpha_loss.backward()
        self.alpha_opt.step()
        # Polyak
        with torch.no_grad():
            for p, pt in zip(self.critic_params, self.target_params):
                pt.mul_(1.0 - self.tau).add_(p, alpha=self.tau)
        return critic_loss.item(), actor_loss.item()


def openblas_core():
    """Name of the OpenBLAS kernel in use (None when OpenBLAS is not the loaded BLAS)."""
    try:
        for lib in _blas_libs():
            try:
                h = ctypes.CDLL(lib)
                h.openblas_get_corename.restype = ctypes.c_char_p
                h.openblas_get_config.restype = ctypes.c_char_p
                return h.openblas_get_corename().decode(), h.openblas_get_config().decode(), lib
            except (OSError, AttributeError):
                continue
    except OSError:
        pass
    return None, None, None


def set_blas_threads(threads):
    """torch.set_num_threads does not reach a 'generic' BLAS: OpenBLAS keeps its own pool (one
    thread per core, busy-waiting), so it is told the same thread count explicitly."""
    for lib in _blas_libs():
        try:
            ctypes.CDLL(lib).openblas_set_num_threads(int(threads))
            return True
        except (OSError, AttributeError):
            continue
    return False


def _blas_libs():
    try:
        with open("/proc/self/maps") as f:
            return sorted({line.split()[-1] for line in f if "blas" in line.lower() and "/" in line})
    except OSError:
        return []


def measure(threads, obs_dim, act_dim, batch, seconds, repeats, seed):
    torch.set_num_threads(threads)
    set_blas_threads(threads)
    torch.manual_seed(seed)
    sac = SacTorch(obs_dim, act_dim)
    n = 100000
    buf_obs = torch.randn(n, obs_dim)
    buf_act = torch.rand(n, act_dim) * 2 - 1
    buf_rew = torch.randn(n)
    buf_next = torch.randn(n, obs_dim)
    buf_done = (torch.rand(n) < 0.01).float()

    def one():
        idx = torch.randint(0, n, (batch,))
        sac.update(buf_obs[idx], buf_act[idx], buf_rew[idx], buf_next[idx], buf_done[idx])

    t0 = time.perf_counter()
    while time.perf_counter() - t0 < 1.0:  # warm-up
        one()
    rates = []
    for _ in range(repeats):
        k = 0
        t0 = time.perf_counter()
        while True:
            one()
            k += 1
            dt = time.perf_counter() - t0
            if dt >= seconds:
                break
        rates.append(k / dt)
    return statistics.median(rates), rates


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seconds", type=float, default=2.0, help="length of one repeat")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--batch", type=int, default=256)
    ap.add_argument("--obs", type=int, default=17)
    ap.add_argument("--act", type=int, default=6)
    ap.add_argument("--threads", type=str, default="1,2")
    args = ap.parse_args()

    # Make sure the BLAS is loaded before asking for its name.
    torch.mm(torch.randn(64, 64), torch.randn(64, 64))
    core, config, lib = openblas_core()
    print(f"torch {torch.__version__}; BLAS: {lib} core={core} ({config})")
    print("OPENBLAS_CORETYPE=%s OPENBLAS_L2_SIZE=%s" %
          (os.environ.get("OPENBLAS_CORETYPE", "<unset>"), os.environ.get("OPENBLAS_L2_SIZE", "<unset>")))
    result = {"bench": "sac_torch", "obs_dim": args.obs, "act_dim": args.act, "hidden": [256, 256],
              "batch": args.batch, "openblas_core": core, "torch_version": torch.__version__}
    for t in [int(x) for x in args.threads.split(",")]:
        med, rates = measure(t, args.obs, args.act, args.batch, args.seconds, args.repeats, seed=0)
        print(f"torch SAC update, {t} thread(s): {med:.1f} updates/s (median of "
              f"{len(rates)}: {', '.join(f'{r:.1f}' for r in rates)})")
        result[f"torch_updates_per_s_{t}t"] = round(med, 2)
    print(json.dumps(result))


if __name__ == "__main__":
    main()
