"""Development: could the type recogniser refuse a prompt naming a type it never read, where the object in view is
one it knows (an open-set rule), without refusing an object of a type it never read named by its own name?

Trained types only (never a held-out type): the trained types are split in two folds by their order
(``anypart.train.lite.training_types``, even and odd places). A recogniser is trained on each fold's types from the
training crops (``anypart train recognizer --cache-dir DIR`` writes them), and scored on the calibration crops of
every trained type: the other fold's names stand for words it never read. The rule: refuse an unread prompt when
the recogniser's top type has probability >= tau and the prompt's embedding is less similar than c to every name of
that type. Printed for a grid of (tau, c): the share of "present" prompts kept (an unseen-type object named by one
of its own names) and of "absent" prompts refused (a known-type object named by an unseen type's name that shares no
word with it), as JSON.

    python scripts/dev_recognizer_folds.py /tmp/recog/recog_train_0_2000_2.npz /tmp/recog/recog_cal_0_300_2.npz \
        --epochs 12 --out docs/results/dev/recognizer_folds_seed0.json
"""
from __future__ import annotations

import argparse
import json
import subprocess

import numpy as np


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("train")
    ap.add_argument("cal")
    ap.add_argument("--epochs", type=int, default=12)
    ap.add_argument("--out")
    a = ap.parse_args()

    import torch

    from anypart.lite.text import shared_encoder
    from anypart.lite.vocabulary import type_names, type_words
    from anypart.train.lite import training_types
    from anypart.lite.recognizer import softmax_probabilities
    from anypart.train.recognizer import train_net

    torch.set_num_threads(2)
    types = training_types()
    tr, cal = dict(np.load(a.train)), dict(np.load(a.cal))
    enc = shared_encoder()
    names = {t: type_names(t) for t in types}
    emb = {t: enc.encode_many(names[t]) for t in types}
    taus = [0.5, 0.7, 0.8, 0.9, 0.95, 0.98]
    cs = [0.3, 0.4, 0.5, 0.6, 0.7]
    counts = {"present": np.zeros((len(taus), len(cs))), "absent": np.zeros((len(taus), len(cs))),
              "absent_unknown_object": np.zeros((len(taus), len(cs)))}
    totals = {k: 0 for k in counts}
    folds = [types[0::2], types[1::2]]
    for k, known in enumerate(folds):
        idx = np.isin(np.array(types)[tr["labels"]], known)
        lab = np.array([known.index(types[y]) for y in tr["labels"][idx]])
        net = train_net({"crops": tr["crops"][idx], "labels": lab}, len(known), epochs=a.epochs, seed=k)
        probs = softmax_probabilities(net, cal["crops"])
        unseen = [t for t in types if t not in known]
        unseen_emb = {t: emb[t] for t in unseen}
        for p, y, whole in zip(probs, cal["labels"], cal["whole"]):
            if not whole:  # objects wholly in view only
                continue
            obj = types[y]
            top = known[int(p.argmax())]
            pmax = float(p.max())
            for t in unseen:
                if t == obj:
                    kind, prompts = "present", range(len(names[t]))
                elif type_words(t) & type_words(obj):
                    continue
                else:
                    kind, prompts = ("absent" if obj in known else "absent_unknown_object"), [0]
                for j in prompts:
                    sim = float((unseen_emb[t][j] @ emb[top].T).max())
                    refuse = np.array([[pmax >= tau and sim < c for c in cs] for tau in taus])
                    counts[kind] += refuse
                    totals[kind] += 1
        print(f"fold {k}: {int(idx.sum())} crops, top-1 on its own types' calibration crops "
              f"{float(np.mean([known[int(p.argmax())] == types[y] for p, y in zip(probs, cal['labels']) if types[y] in known])):.3f}",
              flush=True)
    grid = [{"tau": tau, "c": c, "present_kept": 1 - counts["present"][i, j] / max(totals["present"], 1),
             "absent_refused": counts["absent"][i, j] / max(totals["absent"], 1),
             "absent_unknown_object_refused": counts["absent_unknown_object"][i, j] / max(totals["absent_unknown_object"], 1)}
            for i, tau in enumerate(taus) for j, c in enumerate(cs)]
    for g in grid:
        print(json.dumps({k: round(v, 3) for k, v in g.items()}))
    if a.out:
        code = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
        with open(a.out, "w") as f:
            json.dump({"command": "python scripts/dev_recognizer_folds.py " + " ".join(
                [a.train, a.cal, "--epochs", str(a.epochs)]), "code": code, "folds": folds, "totals": totals,
                "grid": grid}, f, indent=1)


if __name__ == "__main__":
    main()
