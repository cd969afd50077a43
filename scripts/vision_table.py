"""Print docs/perception.md's lite perception tables from the committed bench vision JSON (docs/results/perception/).

    python scripts/vision_table.py            # the seed-11 dataset's runs
    python scripts/vision_table.py --seed 23  # the seed-23 dataset's (the colour check and the object head's veto)
    python scripts/vision_table.py --seed 31  # the seed-31 dataset's (the wide recogniser candidate)
    python scripts/vision_table.py --seed 37  # the seed-37 dataset's (the recogniser's recalibrated gate)
    python scripts/vision_table.py --seed 41  # the seed-41 dataset's (the composite-trained part head candidate)
    python scripts/vision_table.py --seed 43  # the seed-43 dataset's (more composites; unread=objectness)

Each file is the ``--json`` output of ``anypart bench vision --dataset DIR --detector NAME --segmenter NAME``
on one dataset of that seed; its row carries the weights' sha256 and the run the code it measured.
"""
from __future__ import annotations

import json
import pathlib

RESULTS = pathlib.Path(__file__).resolve().parent.parent / "docs" / "results" / "perception"
FILES = [("vision_lite_regions_seed11.json", "lite detector + lite-regions, the head of 3,000 composite scenes and prompt "
                                            "noise (the default)"),
         ("vision_lite_regions_a610d46_seed11.json", "lite detector + lite-regions, the composite-trained part head "
                                                     "(a610d4642b90)"),
         ("vision_lite_regions_7926f20_seed11.json", "lite detector + lite-regions, the part head before composites"),
         ("vision_lite_regions_objhead_seed11.json", "lite-regions object head (not shipped) + lite-regions"),
         ("vision_lite_regions_both_seed11.json", "lite + lite-regions, prompt_words=both (the part word alone beside)"),
         ("vision_lite_regions_v2_seed11.json", "lite + a part head on 40 region features (not shipped)"),
         ("vision_lite_regions_groupnet_candidate_seed11.json",
          "lite + lite-regions + the grouping head (not shipped)"),
         ("vision_lite_dense_seed11_wrong_colour.json", "lite (dense, world-trained)"),
         ("vision_lite_previous_weights_seed11.json", "lite, previous weights (13 old types)")]
FILES_BY_SEED = {11: FILES, 23: [
    ("seed23/vision_lite_colour.json", "lite detector with its colour check + lite-regions"),
    ("seed23/vision_lite_no_colour.json", "lite detector, colour check off (colour_min_share=0) + lite-regions"),
    ("seed23/vision_objhead_veto.json", "lite + the object head's veto (read=veto) + lite-regions"),
    ("seed23/vision_objhead_choose.json", "the object head choosing for names it read + lite-regions"),
    ("seed23/vision_lite_prompt_words_read.json", "lite + lite-regions, prompt_words=read (the part word alone for "
                                                  "an object name the head never read)"),
    ("seed23/vision_lite_prompt_words_part.json", "lite + lite-regions, prompt_words=part (the part word alone)"),
    ("seed23/vision_lite_prompt_words_read_gate.json", "lite + lite-regions, prompt_words=read with the part-word "
                                                       "reading's own gate"),
    ("seed23/vision_lite_recognizer_off.json", "lite detector (recognizer=off) + lite-regions"),
    ("seed23/vision_lite_recognizer_on.json", "lite detector with the type recogniser (recognizer=on) + lite-regions")],
    31: [("seed31/vision_lite_recognizer_off.json", "lite detector (recognizer=off) + lite-regions"),
         ("seed31/vision_lite_recognizer_wide_candidate.json", "lite detector with the wide recogniser candidate (not "
                                                                "shipped) + lite-regions")],
    37: [("seed37/vision_lite_recognizer_off.json", "lite detector (recognizer=off) + lite-regions"),
         ("seed37/vision_lite_recognizer_recalibrated.json", "lite detector with the recogniser, its gate recalibrated "
                                                              "(keep 0.99; the default since) + lite-regions")],
    41: [("seed41/vision_lite_regions_shipped.json", "lite detector + lite-regions, the part head shipped before"),
         ("seed41/vision_lite_regions_shipped_read.json", "the same, prompt_words=read"),
         ("seed41/vision_lite_regions_composites.json", "lite detector + lite-regions, the composite-trained head"),
         ("seed41/vision_lite_regions_composites_read.json", "the same, prompt_words=read")],
    43: [("seed43/vision_lite_regions_shipped.json", "lite detector + lite-regions, the part head shipped before "
                                                     "(a610d4642b90)"),
         ("seed43/vision_lite_regions_candidate.json", "lite detector + lite-regions, the candidate: 3,000 composite "
                                                       "scenes and --text-noise 0.03"),
         ("seed43/vision_lite_regions_shipped_unread_objectness.json", "lite detector with unread=objectness + "
                                                                       "lite-regions (a610d4642b90)"),
         ("seed43/vision_lite_regions_candidate_unread_objectness.json", "lite detector with unread=objectness "
                                                                         "(bounded, 4947906) + the shipped candidate")]}


def pct(v):
    return "" if v is None else f"{100 * v:.1f} %"


def rows(seed: int = 11):
    """(label, the bench's row) of every committed file of a seed, in FILES_BY_SEED's order."""
    for name, label in FILES_BY_SEED[seed]:
        path = RESULTS / name
        if path.exists():
            yield label, json.loads(path.read_text())["rows"][0]


def main() -> None:
    import sys

    seed = int(sys.argv[sys.argv.index("--seed") + 1]) if "--seed" in sys.argv else 11
    print("| perception | types | images | part mIoU | object found | part found | absent trained type accepted "
          "| absent held-out type accepted | wrong colour accepted | absent part accepted | not-a-part word accepted |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for label, row in rows(seed):
        short = ("+".join(x[:12] for x in v.split("+")) for v in row.get("weights_sha256", {}).values())
        sha = " / ".join(dict.fromkeys(short))  # a segmenter with a grouping head: "<part head>+<grouping head>"
        for group, g in row["by_group"].items():
            fa = g.get("false_accept", {})
            print(f"| {label} `{sha}` | {group} | {g['n']} | {g['miou']:.3f} | {pct(g.get('object_found'))} | "
                  f"{pct(g.get('part_found'))} | {pct(fa.get('absent trained type', {}).get('rate'))} | "
                  f"{pct(fa.get('absent held-out type', {}).get('rate'))} | {pct(fa.get('wrong colour', {}).get('rate'))} | "
                  f"{pct(fa.get('absent part', {}).get('rate'))} | "
                  f"{pct(fa.get('not a part', {}).get('rate'))} |")
    print()
    print("| perception | part mIoU single | part mIoU clutter | boxes IoU < 0.8 | detector ms | segmenter ms | peak MB "
          "| trained part words | held-out part words |")
    print("|---|---|---|---|---|---|---|---|---|")
    for label, r in rows(seed):
        w = r.get("by_part_word", {})
        print(f"| {label} | {r['miou_single']:.3f} | {r['miou_multi']:.3f} | {pct(r['box_iou_lt_0.8'])} | "
              f"{r['detector_ms']:.0f} | {r['segmenter_ms']:.0f} | {r['peak_rss_mb']:.0f} | "
              f"{w.get('trained part words', {}).get('miou', float('nan')):.3f} | "
              f"{w.get('held-out part words', {}).get('miou', float('nan')):.3f} |")


if __name__ == "__main__":
    main()
