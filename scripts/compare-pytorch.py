#!/usr/bin/python3
"""Side by side with PyTorch (optional; the project never needs it): Debian's python3-torch.

1. Interop: builds nn.Sequential from a saved network's `architecture`, loads its tensors, and
   checks its Q values for the fixed layout's picture (player at --state, goal --goal) against
   `taskalgebra-cli dqn q` (the same input from `game observe`).
2. Speed: one DQN update of the thesis network (batch 32: forward, backward and Adam on the batch,
   plus the target network's forward on the next states), the median of --runs, on 1 and 2
   threads; compare with `taskalgebra-cli bench --only dqn` (dqn_update_ms) run beside it.

Usage: scripts/compare-pytorch.py --cli build/app/cli/taskalgebra-cli --net FILE.npz [--runs 21]
Prints JSON lines.
"""
import argparse, json, os, subprocess, sys, tempfile, time

import numpy as np
import torch
from torch import nn


def build(architecture):
    layers = []
    for spec in architecture:
        t = spec["type"]
        if t == "conv2d":
            layers.append((spec["name"], nn.Conv2d(spec["in"], spec["out"], spec["kernel"], spec["stride"], spec["padding"])))
        elif t == "linear":
            layers.append((spec["name"], nn.Linear(spec["in"], spec["out"])))
        elif t == "relu":
            layers.append((f"relu{len(layers)}", nn.ReLU()))
        elif t == "flatten":
            layers.append((f"flatten{len(layers)}", nn.Flatten()))
        else:
            raise ValueError(f"unknown layer type {t}")
    return nn.Sequential(__import__("collections").OrderedDict(layers))


def load(path):
    d = np.load(path, allow_pickle=False)
    meta = json.loads(str(d["meta"]))
    net = build(meta["architecture"])
    state = {k: torch.from_numpy(d[k]) for k in d.files if k != "meta"}
    net.load_state_dict(state, strict=True)  # the state_dict names and layouts are the project's
    return net, meta


def interop(cli, path, state, goal):
    net, meta = load(path)
    size = meta["input"]["height"]
    with tempfile.TemporaryDirectory() as tmp:
        obs, gim = os.path.join(tmp, "o.npy"), os.path.join(tmp, "g.npy")
        subprocess.run([cli, "game", "observe", "--state", state, "--size", str(size), "--out", obs], check=True)
        subprocess.run([cli, "game", "observe", "--goal", goal, "--size", str(size), "--out", gim], check=True)
        x = np.concatenate([np.load(obs), np.load(gim)], axis=2).transpose(2, 0, 1)[None].astype(np.float32) / 255
    with torch.no_grad():
        theirs = net(torch.from_numpy(x))[0].numpy()
    ours = np.array(json.loads(subprocess.run([cli, "dqn", "q", "--load", path, "--state", state, "--goal", goal, "--json"], check=True,
                                              capture_output=True, text=True).stdout)["q"])
    return {"name": "pytorch_interop", "state": state, "goal": goal, "max_abs_difference": float(np.abs(theirs - ours).max()), "q_torch": theirs.tolist(), "q_ours": ours.tolist()}


def update_ms(threads, runs):
    torch.set_num_threads(threads)
    torch.manual_seed(0)
    arch = [{"type": "conv2d", "name": "conv1", "in": 6, "out": 32, "kernel": 8, "stride": 4, "padding": 0}, {"type": "relu"},
            {"type": "conv2d", "name": "conv2", "in": 32, "out": 64, "kernel": 4, "stride": 2, "padding": 0}, {"type": "relu"},
            {"type": "conv2d", "name": "conv3", "in": 64, "out": 64, "kernel": 3, "stride": 1, "padding": 0}, {"type": "relu"},
            {"type": "flatten"}, {"type": "linear", "name": "linear1", "in": 3136, "out": 512}, {"type": "relu"},
            {"type": "linear", "name": "linear2", "in": 512, "out": 5}]
    online, target = build(arch), build(arch)
    target.load_state_dict(online.state_dict())
    opt = torch.optim.Adam(online.parameters(), lr=1e-4)
    now, nxt = torch.rand(32, 6, 84, 84), torch.rand(32, 6, 84, 84)
    actions, rewards = torch.randint(0, 5, (32,)), torch.rand(32)
    times = []
    for r in range(runs + 2):
        start = time.perf_counter()
        with torch.no_grad():
            y = rewards + 0.95 * target(nxt).max(1).values
        q = online(now).gather(1, actions[:, None])[:, 0]
        loss = nn.functional.smooth_l1_loss(q, y)
        opt.zero_grad()
        loss.backward()
        opt.step()
        if r >= 2:  # two warm-up updates
            times.append((time.perf_counter() - start) * 1e3)
    return sorted(times)[len(times) // 2]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--cli", required=True)
    p.add_argument("--net", help="a saved network to check interop on")
    p.add_argument("--state", default="3,4")
    p.add_argument("--goal", default="blue-circle")
    p.add_argument("--runs", type=int, default=21)
    a = p.parse_args()
    if a.net:
        print(json.dumps(interop(a.cli, a.net, a.state, a.goal)))
    print(json.dumps({"name": "pytorch_dqn_update", "torch": torch.__version__, "update_ms_1_thread": update_ms(1, a.runs),
                      "update_ms_2_threads": update_ms(2, a.runs), "runs": a.runs}))


if __name__ == "__main__":
    sys.exit(main())
