"""Part-segmenter backends by name."""
from __future__ import annotations

from anypart.backend import Registry, register_own

DEFAULT_SEGMENTER = "clipseg"

SEGMENTER_BACKENDS = Registry("segmenter")
SEGMENTER_BACKENDS.register("clipseg", "anypart.segmenter.backends.clipseg:CLIPSegBackend",
                            "CIDAS/clipseg-rd64-refined", "CLIPSeg rd64 refined, thresholded")
SEGMENTER_BACKENDS.register("vlpart-r50", "anypart.segmenter.backends.vlpart:VLPartBackend",
                            "vlpart/r50_pascalpart", "VLPart R50 (needs detectron2)")
SEGMENTER_BACKENDS.register("vlpart-swinb", "anypart.segmenter.backends.vlpart:VLPartBackend",
                            "vlpart/swinbase_cascade_pascalpart", "VLPart Swin-B (needs detectron2)")
SEGMENTER_BACKENDS.register("vlpart-r50-joint", "anypart.segmenter.backends.vlpart:VLPartBackend",
                            "vlpart/r50_lvis_paco_pascalpart_partimagenet",
                            "VLPart R50, LVIS+PACO+PascalPart+PartImageNet (needs detectron2)")
SEGMENTER_BACKENDS.register("vlpart-swinb-joint", "anypart.segmenter.backends.vlpart:VLPartBackend",
                            "vlpart/swinbase_cascade_lvis_paco_pascalpart_partimagenet",
                            "VLPart Swin-B, LVIS+PACO+PascalPart+PartImageNet (needs detectron2)")
SEGMENTER_BACKENDS.register("grounded-sam", "anypart.segmenter.backends.grounded_sam:GroundedSamBackend",
                            "facebook/sam-vit-base", "open-vocabulary detector box on the crop prompting SAM")
SEGMENTER_BACKENDS.register("grounded-sam2", "anypart.segmenter.backends.grounded_sam:GroundedSamBackend",
                            "facebook/sam2.1-hiera-tiny", "open-vocabulary detector box on the crop prompting SAM 2.1")
register_own(SEGMENTER_BACKENDS)


def default_segmenter() -> str:
    """clipseg when its weights are found offline, else lite-regions (whose weights ship in the package; chosen
    over lite by the seed-11 vision benchmark, held-out types included: docs/perception.md), else lite."""
    from anypart.lite.head_files import weights_present  # torch-free: listing models loads none
    from anypart.weights import resolve

    if resolve(DEFAULT_SEGMENTER, "CIDAS/clipseg-rd64-refined") is not None:
        return DEFAULT_SEGMENTER
    return "lite-regions" if weights_present() else "lite"
