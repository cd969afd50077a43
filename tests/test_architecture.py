"""The package's layers, from its import graph: a floor that imports no service or application, services that
import the floor only (never another service), applications on top, and no import cycle anywhere.

The graph is read from the source (every ``import`` / ``from ... import`` at any depth, lazy ones inside
functions included), mapped through the package-dir table of pyproject.toml as the installed package is.
The model services share one shape (base, stage, server, registry, backends), and every backend their
registries name derives from its service's contract.
"""
from __future__ import annotations

import ast
import os
import tomllib
from collections import defaultdict

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SERVICES = ("anypart.detector", "anypart.segmenter", "anypart.grasp", "anypart.orchestrator")
# applications: the robot client, the command line, benchmarks, training, running the cluster
APPS = ("anypart.__main__", "anypart.robot", "anypart.cli", "anypart.bench", "anypart.train", "anypart.cluster")
# the folder that holds each layer's files: the floor in anypart/, services in services/, applications in apps/
# and robot_client/; the one exception is anypart/__main__.py, the `python -m anypart` entry (a call to the CLI)
FOLDERS = {"floor": ("anypart",), "service": ("services",), "app": ("apps", "robot_client")}
ENTRY_POINTS = ("anypart.__main__",)
# the model services, each in one shape: the contract its backends implement (base.py, the class named here), the
# stage as a function (stage.py), a thin gRPC adapter over the stage (server.py), the backends by name
# (registry.py) and the backends, a backend's own files together in backends/ (a module, or a package)
MODEL_SERVICES = {"detector": "DetectorBackend", "segmenter": "SegmenterBackend", "grasp": "GraspBackend"}
SHAPE = ("base.py", "stage.py", "server.py", "registry.py", os.path.join("backends", "__init__.py"))


def _modules() -> dict[str, str]:
    with open(os.path.join(ROOT, "pyproject.toml"), "rb") as f:
        dirs = tomllib.load(f)["tool"]["setuptools"]["package-dir"]
    mods = {}
    for pkg, d in dirs.items():
        for dp, _, files in os.walk(os.path.join(ROOT, d)):
            if "__pycache__" in dp:
                continue
            for fn in files:
                if not fn.endswith(".py"):
                    continue
                rel = os.path.relpath(os.path.join(dp, fn), os.path.join(ROOT, d))[:-3].replace(os.sep, ".")
                name = pkg if rel == "__init__" else f"{pkg}.{rel.removesuffix('.__init__')}"
                if pkg == "anypart" and any(name == p or name.startswith(p + ".") for p in dirs if p != "anypart"):
                    continue  # a folder mapped to another package
                mods[name] = os.path.join(dp, fn)
    return mods


def _graph() -> dict[str, set[str]]:
    mods = _modules()
    edges: dict[str, set[str]] = defaultdict(set)
    for m, path in mods.items():
        for node in ast.walk(ast.parse(open(path).read(), path)):
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                names = [node.module] + [f"{node.module}.{a.name}" for a in node.names]
            else:
                continue
            for n in names:
                while n and n not in mods:
                    n = n.rpartition(".")[0]
                if n and n != m:
                    edges[m].add(n)
    return {m: edges[m] for m in mods}


def _under(m: str, prefixes) -> str | None:
    return next((p for p in prefixes if m == p or m.startswith(p + ".")), None)


def _layer(m: str) -> str:
    return "service" if _under(m, SERVICES) else "app" if _under(m, APPS) else "floor"


def test_the_graph_is_read():
    g = _graph()
    assert len(g) > 60 and "anypart.grasp.backends.antipodal" in g and "anypart.robot.trials" in g
    assert "anypart.grasp.quality" in g["anypart.grasp.backends.antipodal"]  # lazy imports count too
    assert "anypart.robot.executor" in g["anypart.bench.grasp_sim"]


def test_the_floor_imports_no_service_and_no_application():
    g = _graph()
    bad = {m: sorted(n for n in out if _layer(n) != "floor") for m, out in g.items() if _layer(m) == "floor"}
    assert not {m: v for m, v in bad.items() if v}


def test_services_import_only_the_floor_and_themselves():
    g = _graph()
    bad = {}
    for m, out in g.items():
        own = _under(m, SERVICES)
        if own:
            wrong = sorted(n for n in out if _layer(n) == "app" or (_layer(n) == "service" and _under(n, SERVICES) != own))
            if wrong:
                bad[m] = wrong
    assert not bad


def test_no_import_cycles():
    g = _graph()
    index, low, stack, on, cycles = {}, {}, [], set(), []

    def visit(v):  # Tarjan's strongly connected components
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in g.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                cycles.append(sorted(comp))

    for v in g:
        if v not in index:
            visit(v)
    assert not cycles


def test_a_files_folder_tells_its_layer():
    wrong = {}
    for m, path in _modules().items():
        top = os.path.relpath(path, ROOT).split(os.sep)[0]
        if m not in ENTRY_POINTS and top not in FOLDERS[_layer(m)]:
            wrong[m] = (top, _layer(m))
    assert not wrong, wrong
    assert _layer("anypart.cluster.launcher") == "app" and _layer("anypart.lite.partnet") == "floor"


def test_every_model_service_has_the_same_shape():
    g = _graph()
    missing = {svc: [f for f in SHAPE if not os.path.isfile(os.path.join(ROOT, "services", svc, f))]
               for svc in MODEL_SERVICES}
    assert not {svc: fs for svc, fs in missing.items() if fs}
    assert all(f"anypart.{svc}.stage" in g[f"anypart.{svc}.server"] for svc in MODEL_SERVICES)  # the adapter's stage


def test_every_registered_backend_implements_its_services_contract():
    import importlib

    wrong = {}
    for svc, base in MODEL_SERVICES.items():
        reg = getattr(importlib.import_module(f"anypart.{svc}.registry"), f"{svc.upper()}_BACKENDS")
        contract = getattr(importlib.import_module(f"anypart.{svc}.base"), base)
        for e in reg.entries():
            cls = reg.resolve_class(e.name)  # imports the backend's module (its model loads only at load())
            if not issubclass(cls, contract):
                wrong[f"{svc}:{e.name}"] = f"{cls.__module__}.{cls.__qualname__}"
    assert not wrong, wrong
