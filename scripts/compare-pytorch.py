#!/usr/bin/python3
"""Side by side with PyTorch (optional; the project never needs it): Debian's python3-torch.

1. Interop: builds nn.Sequential from a saved network's `architecture`, loads its tensors, and
   checks its Q values for the fixed layout's picture (player at --state, goal --goal) against
   `taskalgebra-cli dqn q` (the same input from `game observe`).
2. Fairness: numpy's and PyTorch's 1024 x 1024 float32 product must reach 50 GFLOP/s (an optimised
   BLAS such as Debian's libopenblas0-pthread; the reference BLAS gives about 4): otherwise it refuses.
3. Speed, thesis and compact networks: one DQN update (batch 32: forward, backward and Adam on the
   batch, plus the target network's forward on the next states) and the GPI action over 6 goals,
   the median of --runs on 1 and on 2 threads and the better of the two; compare with
   `taskalgebra-cli bench --only dqn` (dqn_update_ms, compact_update_ms, dqn_select_ms,
   compact_select_ms) run beside it.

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


THESIS = ([{"type": "conv2d", "name": "conv1", "in": 6, "out": 32, "kernel": 8, "stride": 4, "padding": 0}, {"type": "relu"},
           {"type": "conv2d", "name": "conv2", "in": 32, "out": 64, "kernel": 4, "stride": 2, "padding": 0}, {"type": "relu"},
           {"type": "conv2d", "name": "conv3", "in": 64, "out": 64, "kernel": 3, "stride": 1, "padding": 0}, {"type": "relu"},
           {"type": "flatten"}, {"type": "linear", "name": "linear1", "in": 3136, "out": 512}, {"type": "relu"},
           {"type": "linear", "name": "linear2", "in": 512, "out": 5}], 84)
COMPACT = ([{"type": "conv2d", "name": "conv1", "in": 6, "out": 32, "kernel": 4, "stride": 4, "padding": 0}, {"type": "relu"},
            {"type": "conv2d", "name": "conv2", "in": 32, "out": 16, "kernel": 1, "stride": 1, "padding": 0}, {"type": "relu"},
            {"type": "flatten"}, {"type": "linear", "name": "linear1", "in": 1600, "out": 256}, {"type": "relu"},
            {"type": "linear", "name": "linear2", "in": 256, "out": 256}, {"type": "relu"},
            {"type": "linear", "name": "linear3", "in": 256, "out": 256}, {"type": "relu"},
            {"type": "linear", "name": "linear4", "in": 256, "out": 5}], 40)


def median_ms(step, runs):
    for _ in range(2):  # warm-up
        step()
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        step()
        times.append((time.perf_counter() - start) * 1e3)
    return sorted(times)[len(times) // 2]


def update_ms(network, threads, runs):
    """One DQN update, batch 32: forward, backward and Adam, plus the target network's forward."""
    arch, size = network
    torch.set_num_threads(threads)
    torch.manual_seed(0)
    online, target = build(arch), build(arch)
    target.load_state_dict(online.state_dict())
    opt = torch.optim.Adam(online.parameters(), lr=1e-4)
    now, nxt = torch.rand(32, 6, size, size), torch.rand(32, 6, size, size)
    actions, rewards = torch.randint(0, 5, (32,)), torch.rand(32)

    def step():
        with torch.no_grad():
            y = rewards + 0.95 * target(nxt).max(1).values
        q = online(now).gather(1, actions[:, None])[:, 0]
        loss = nn.functional.smooth_l1_loss(q, y)
        opt.zero_grad()
        loss.backward()
        opt.step()
    return median_ms(step, runs)


def gpi_ms(network, threads, runs):
    """The GPI action over 6 goals: one board with each goal image, argmax_a max_g Q(s, g, a)."""
    arch, size = network
    torch.set_num_threads(threads)
    net = build(arch)
    x = torch.rand(6, 6, size, size)

    def step():
        with torch.no_grad():
            int(net(x).max(0).values.argmax())
    return median_ms(step, runs)


def sgemm_gflops(library, runs=9):
    """A 1024 x 1024 float32 product in numpy or PyTorch: what their BLAS gives."""
    if library == "numpy":
        a, b = np.random.rand(1024, 1024).astype(np.float32), np.random.rand(1024, 1024).astype(np.float32)
        step = lambda: a @ b
    else:
        a, b = torch.rand(1024, 1024), torch.rand(1024, 1024)
        step = lambda: torch.mm(a, b)
    return 2 * 1024 ** 3 / (median_ms(step, runs) / 1e3) / 1e9


def best_of_threads(measure, network, runs):
    """PyTorch on 1 and 2 threads, the faster one (a fair comparison takes PyTorch at its best)."""
    one, two = measure(network, 1, runs), measure(network, 2, runs)
    return {"ms_1_thread": one, "ms_2_threads": two, "best_ms": min(one, two)}


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--cli", required=True)
    p.add_argument("--net", help="a saved network to check interop on")
    p.add_argument("--state", default="3,4")
    p.add_argument("--goal", default="blue-circle")
    p.add_argument("--runs", type=int, default=21)
    p.add_argument("--unfair", action="store_true", help="time even on a reference BLAS (below 50 GFLOP/s), as an unfair baseline")
    a = p.parse_args()
    torch.set_num_threads(max(1, os.cpu_count() or 1))
    blas = {"numpy_sgemm_gflops": sgemm_gflops("numpy"), "torch_sgemm_gflops": sgemm_gflops("torch")}
    print(json.dumps(dict(name="blas", **blas)))
    if min(blas.values()) < 50 and not a.unfair:
        print("refused: numpy or PyTorch multiplies 1024 x 1024 float32 matrices at under 50 GFLOP/s, the reference BLAS's rate: "
              "install an optimised BLAS (sudo apt-get install libopenblas0-pthread) so the comparison is fair, or pass --unfair", file=sys.stderr)
        return 3
    if a.net:
        print(json.dumps(interop(a.cli, a.net, a.state, a.goal)))
    for label, network in (("thesis", THESIS), ("compact", COMPACT)):
        print(json.dumps({"name": "pytorch_" + label, "torch": torch.__version__, "runs": a.runs,
                          "update": best_of_threads(update_ms, network, a.runs), "gpi_6_goals": best_of_threads(gpi_ms, network, a.runs)}))


if __name__ == "__main__":
    sys.exit(main())
