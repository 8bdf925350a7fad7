#!/usr/bin/env python3
"""Checks the code's shape: includes run one way (core <- render <- figures <- app; render
includes nothing that learns, solves or runs experiments, directly or through another header;
inside core/, each folder includes only the folders beneath it, by their names), no source file
over 400 lines and no function over 80.

usage: structure.py ROOT     Prints each breach and exits 1 if there is any.
Functions are found as the code is written here: a definition starts at column 0 and ends at
the first '}' at column 0 after it.
"""
import os
import re
import sys

MAX_FILE_LINES = 400
MAX_FUNCTION_LINES = 80
# headers of core/ that learn, solve, evaluate or run experiments: not for render/
LEARNING = {"exact_solver.hpp", "experiments.hpp", "learning.hpp", "learning_run.hpp", "tabular_learner.hpp", "model_learner.hpp",
            "law_check.hpp", "rollouts.hpp", "verify.hpp", "scenarios.hpp", "solvable.hpp", "grid_env.hpp",
            # the networks: trained, composed, evaluated and played
            "dqn_eval.hpp", "dqn_training.hpp", "exact_composition.hpp", "extended_dqn.hpp", "game_values.hpp", "network_algebra.hpp",
            "network_probe.hpp", "network_set.hpp", "replay.hpp", "game_oracle.hpp", "game_env.hpp", "optim.hpp"}
# core/'s folders and the ones each may include (besides itself): the layers of the engine
BENEATH = {"support": set(), "nn": {"support"}, "problem": {"support"}}
BENEATH["algebra"] = BENEATH["problem"] | {"problem"}
BENEATH["evf"] = BENEATH["algebra"] | {"algebra"}
BENEATH["learn"] = BENEATH["evf"] | {"evf"}
BENEATH["game"] = BENEATH["evf"] | {"evf"}
BENEATH["experiments"] = BENEATH["learn"] | {"learn"}
BENEATH["dqn"] = BENEATH["game"] | {"game", "nn"}
BENEATH["temporal"] = BENEATH["dqn"] | {"dqn", "learn"}
BENEATH["io"] = BENEATH["dqn"] | {"dqn"}
DEFINITION = re.compile(r"^[A-Za-z_][\w:<>,\s\*&~\[\]]*\([^;]*$")


def sources(root, folder):
    for base, _, files in os.walk(os.path.join(root, folder)):
        for f in sorted(files):
            if f.endswith((".cpp", ".hpp")):
                yield os.path.join(base, f)


def headers_of(root, folder):
    return {os.path.basename(p) for p in sources(root, folder) if p.endswith(".hpp")}


def quoted_includes(path):
    with open(path, encoding="utf-8") as f:
        return [m.group(1) for m in re.finditer(r'^#include "([^"]+)"', f.read(), re.M)]


def reached_through(path, headers, forbidden):
    """The include chain from path to the first forbidden header it reaches, or None."""
    seen, queue = set(), [(path, [])]
    while queue:
        current, chain = queue.pop(0)
        for inc in quoted_includes(current):
            name = os.path.basename(inc)
            if name in forbidden:
                return chain + [name]
            if name not in seen and name in headers:
                seen.add(name)
                queue.append((headers[name], chain + [name]))
    return None


def long_functions(lines):
    start = None
    for i, line in enumerate(lines):
        if start is None:
            if DEFINITION.match(line) and not line.startswith(("namespace", "struct", "class", "enum", "using", "template", "#")):
                start = i
        elif line.startswith("}"):
            if i - start + 1 > MAX_FUNCTION_LINES:
                yield start + 1, i - start + 1, lines[start].strip()
            start = None
        elif line and not line[0].isspace() and not line.startswith(("//", "#", ")")) and "{" not in lines[start] + "".join(lines[start + 1:i + 1]):
            start = None  # a declaration, not a definition


def core_layer_breach(rel, number, include):
    """An include of core/ that names no folder, or a folder above the includer's."""
    mine = rel.split("/")[1]
    if mine not in BENEATH:
        return [f"{rel}: core/ files live in its folders ({', '.join(sorted(BENEATH))})"]
    target = include.split("/")[0] if "/" in include else None
    if target is None:
        return [f"{rel}:{number}: the include \"{include}\" names no folder of core/"]
    if target != mine and target not in BENEATH[mine]:
        return [f"{rel}:{number}: core/{mine} must not include core/{target} ({include}): it is not beneath it"]
    return []


def main():
    root = sys.argv[1]
    breaches = []
    app, figures = headers_of(root, "app"), headers_of(root, "figures")
    forbidden = {"core": headers_of(root, "render") | figures | app, "render": LEARNING | figures | app, "figures": app}
    for folder in ("core", "render", "figures", "app", "tests"):
        for path in sources(root, folder):
            rel = os.path.relpath(path, root)
            lines = open(path, encoding="utf-8").read().split("\n")
            if len(lines) - 1 > MAX_FILE_LINES:
                breaches.append(f"{rel}: {len(lines) - 1} lines (at most {MAX_FILE_LINES})")
            for number, length, head in long_functions(lines):
                breaches.append(f"{rel}:{number}: a function of {length} lines (at most {MAX_FUNCTION_LINES}): {head[:70]}")
            for number, line in enumerate(lines, 1):
                m = re.match(r'#include "([^"]+)"', line)
                if m and os.path.basename(m.group(1)) in forbidden.get(folder, set()):
                    breaches.append(f"{rel}:{number}: {folder}/ must not include {m.group(1)}")
                if m and folder == "core":
                    breaches += core_layer_breach(rel, number, m.group(1))
    headers = {os.path.basename(p): p for folder in ("core", "render", "figures", "app") for p in sources(root, folder) if p.endswith(".hpp")}
    for path in sources(root, "render"):
        chain = reached_through(path, headers, forbidden["render"])
        if chain and len(chain) > 1:  # one step is a direct include, reported above
            breaches.append(f"{os.path.relpath(path, root)}: render/ reaches {chain[-1]} through " + " -> ".join(chain[:-1]))
    for b in breaches:
        print(b)
    print(f"{len(breaches)} breaches" if breaches else "the includes run one way; no file or function too long")
    return 1 if breaches else 0


if __name__ == "__main__":
    sys.exit(main())
