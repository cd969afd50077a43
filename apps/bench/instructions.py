"""``anypart bench instructions``: the resolver against instructions written for it, by split and phrasing kind.

Two sets in ``apps/bench/instructions/``: ``dev.tsv`` (the rules were written against it) and
``heldout.tsv`` (written before the rules, never used to tune them). Kinds: ``explicit`` (the part is
named), ``task`` (a task names it: "pour from the jug") and ``ambiguous`` (several objects in view fit:
correct only as an AmbiguousInstruction naming exactly them).

Correct (object, part): the resolved object's words plus its canonical qualifiers equal the intended
object's (qualifier words canonicalised), and the part matches. Two scores for the part: ``strict``
(the resolver's first part) and ``first_present`` (its first candidate the object's type has, from the
world's part lists: what the cluster does when the part segmenter says NOT_FOUND for an absent part).
"""
from __future__ import annotations

import pathlib
import statistics
import time

DATA = pathlib.Path(__file__).resolve().parent / "instructions"
SPLITS = ("dev", "heldout")
KINDS = ("explicit", "task", "ambiguous")


def load(split: str) -> list[dict]:
    rows = []
    for line in (DATA / f"{split}.tsv").read_text().splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        kind, text, objects, obj, part = line.split("\t")
        rows.append({"kind": kind, "text": text, "objects": [o.strip() for o in objects.split(",") if o.strip()],
                     "object": obj, "part": part})
    return rows


def _canon_words(phrase: str) -> set[str]:
    from anypart.instructions.affordances import QUALIFIERS

    return {QUALIFIERS.get(w, w) for w in phrase.split()}


def _type_parts(obj: str) -> tuple[str, ...]:
    from anypart.robot.objects.families import family_of

    f = family_of(obj)
    return f.parts if f is not None else ()


def evaluate(split: str, backend: str = "rules", **options) -> dict:
    from anypart.errors import AnyPartError
    from anypart.instructions import AmbiguousInstruction, get_backend

    b = get_backend(backend, **options)
    rows = load(split)
    out_rows, times = [], []
    for r in rows:
        t0 = time.perf_counter()
        try:
            res = b.resolve(r["text"], r["objects"] or None)
            err = None
        except AmbiguousInstruction as e:
            res, err = None, e
        except AnyPartError as e:
            res, err = None, e
        times.append((time.perf_counter() - t0) * 1000.0)
        if r["kind"] == "ambiguous":
            ok = isinstance(err, AmbiguousInstruction) and sorted(err.candidates) == sorted(r["part"].split("|"))
            ok_present = ok
            got = f"ambiguous: {err.candidates}" if isinstance(err, AmbiguousInstruction) else \
                (res.as_dict() if res else str(err))
        elif res is None:
            ok = ok_present = False
            got = str(err)
        else:
            obj_ok = _canon_words(res.object) | set(res.qualifiers) == _canon_words(r["object"])
            ok = obj_ok and res.part == r["part"]
            parts = _type_parts(res.object)
            first = next((p for p in res.part_candidates if p in parts), res.part) if parts else res.part
            ok_present = obj_ok and first == r["part"]
            got = res.as_dict()
        out_rows.append({**r, "correct": ok, "correct_first_present": ok_present, "got": got})
    by_kind = {}
    for k in KINDS:
        rs = [x for x in out_rows if x["kind"] == k]
        if rs:
            by_kind[k] = {"n": len(rs), "strict": sum(x["correct"] for x in rs) / len(rs),
                          "first_present": sum(x["correct_first_present"] for x in rs) / len(rs)}
    return {"split": split, "backend": backend, "n": len(out_rows), "by_kind": by_kind,
            "strict": sum(x["correct"] for x in out_rows) / len(out_rows),
            "first_present": sum(x["correct_first_present"] for x in out_rows) / len(out_rows),
            "ms_per_instruction": {"median": statistics.median(times), "p95": sorted(times)[int(0.95 * (len(times) - 1))],
                                   "max": max(times)},
            "wrong": [x for x in out_rows if not x["correct_first_present"]]}
