"""The backend lifecycle every model follows, and the registry that picks one by name.

Lifecycle (as Triton's python backend): ``load()`` (may raise MissingWeights), ``warmup()``,
``execute`` (a stage-specific method), ``unload()``. Backends are registered by name with an
import path, so heavy imports (torch, transformers) happen only when that backend is chosen.
"""
from __future__ import annotations

import importlib
from dataclasses import dataclass, field
from typing import Any, Callable

from anypart.errors import InvalidArgument


class Backend:
    """Base class. Subclasses set ``stage`` and implement ``load`` and their execute method."""

    stage: str = ""
    default_model_id: str = ""
    preferred_threads: int | None = None  # compute threads this model runs best with (None: every CPU); see serving.threads

    def __init__(self, name: str, model_id: str | None = None, device: str | None = None, **options: Any):
        self.name = name
        self.model_id = model_id or self.default_model_id
        self.device = device or "cpu"
        self.options = options
        self.loaded = False
        self.message = ""

    @property
    def threads(self) -> int | None:
        """Compute threads for this model (torch's pool at load); the server sets them from its thread budget."""
        return self.options.get("threads")

    @threads.setter
    def threads(self, n: int | None) -> None:
        self.options["threads"] = n

    # ---- lifecycle
    def weights_present(self) -> bool:
        return True

    def load(self) -> None:
        self.loaded = True

    def warmup(self) -> None:
        """Run one small input through the model so the first request is not slow."""

    def unload(self) -> None:
        self.loaded = False

    def describe(self) -> dict[str, Any]:
        return {"name": self.name, "model_id": self.model_id, "device": self.device,
                "weights_present": bool(self.weights_present()), "loaded": self.loaded,
                "message": self.message, "stage": self.stage}


@dataclass
class Entry:
    name: str
    target: str | Callable[..., Backend]  # "module:Class" (imported when chosen) or a factory
    model_id: str = ""
    summary: str = ""
    options: dict[str, Any] = field(default_factory=dict)
    mock: bool = False  # a stand-in without a model (answers from known scenes), listed apart from the models


class Registry:
    """Backends of one stage, by name."""

    def __init__(self, stage: str, fallback: Callable[[str], Entry | None] | None = None):
        self.stage = stage
        self._entries: dict[str, Entry] = {}
        self._fallback = fallback

    def register(self, name: str, target: str | Callable[..., Backend], model_id: str = "", summary: str = "",
                 mock: bool = False, **options: Any) -> None:
        self._entries[name] = Entry(name, target, model_id, summary, options, mock)

    def names(self, mocks: bool = True) -> list[str]:
        """Registered names; ``mocks=False`` leaves out the stand-ins that run no model."""
        return [n for n, e in self._entries.items() if mocks or not e.mock]

    def entries(self) -> list[Entry]:
        return list(self._entries.values())

    def entry(self, name: str) -> Entry:
        if name in self._entries:
            return self._entries[name]
        if ":" in name and not name.startswith(("/", ".")):  # a plugin: "package.module:Class"
            return Entry(name, name)
        if self._fallback is not None:
            e = self._fallback(name)
            if e is not None:
                return e
        raise InvalidArgument(f"unknown {self.stage} backend {name!r}; known: {', '.join(self.names())}",
                              field="backend")

    def resolve_class(self, name: str) -> Callable[..., Backend]:
        target = self.entry(name).target
        if isinstance(target, str):
            mod, _, attr = target.partition(":")
            return getattr(importlib.import_module(mod), attr)
        return target

    def create(self, name: str, **kwargs: Any) -> Backend:
        e = self.entry(name)
        cls = self.resolve_class(name)
        opts = {**e.options, **{k: v for k, v in kwargs.items() if v is not None}}
        opts.setdefault("model_id", e.model_id or None)
        return cls(name=name, **opts)


# What this project's own backends are in each model service (:func:`register_own`): the regions one and the mock.
OWN_SUMMARIES = {
    "detector": ("above-plane object proposals scored by a text-conditioned head trained here (weights in the "
                 "package; needs depth)", "mock: boxes the objects of anypart.synthetic scenes by colour (tests, "
                 "benchmarks)"),
    "segmenter": ("class-agnostic regions of the crop (depth, colour) scored by a text-conditioned head trained here "
                  "(weights in the package)", "mock: masks the parts of anypart.synthetic scenes by colour"),
}


def register_own(registry: Registry) -> None:
    """The three backends this project trains or mocks, the same in every model service (``registry.stage``:
    "detector" or "segmenter"): ``lite`` (the dense RGB-D network), ``lite-regions`` (class-agnostic regions
    scored by a text-conditioned head) and ``synthetic`` (the mock of :mod:`anypart.synthetic` scenes), described
    by :data:`OWN_SUMMARIES`; the classes are ``Lite<Stage>``, ``LiteRegions<Stage>`` and ``Synthetic<Stage>`` in
    ``anypart.<stage>.backends``."""
    pkg, cls = f"anypart.{registry.stage}.backends", registry.stage.capitalize()
    regions, synthetic = OWN_SUMMARIES[registry.stage]
    registry.register("lite", f"{pkg}.lite:Lite{cls}", "anypart/lite",
                      "our RGB-D model trained on this project's simulator (weights in the package)")
    registry.register("lite-regions", f"{pkg}.lite_regions:LiteRegions{cls}", "anypart/lite-regions", regions)
    registry.register("synthetic", f"{pkg}.synthetic:Synthetic{cls}", "anypart/synthetic", synthetic, mock=True)
