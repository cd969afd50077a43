"""Tiny random HF models, built at test time and saved like real weights (save_pretrained), so that
backends load them through the same from_pretrained(dir, local_files_only=True) path.

Tokenisation is real and offline: the CLIP BPE vocabulary (49,408 tokens) from the open-clip-torch
wheel, found without importing open_clip (it imports torchvision, which does not work here).
"""
from __future__ import annotations

import functools
import gzip
import importlib.util
import json
import os
import pathlib


@functools.lru_cache(maxsize=1)
def clip_vocab() -> tuple[dict, list]:
    spec = importlib.util.find_spec("open_clip")
    if spec is None:
        raise FileNotFoundError("open-clip-torch is not installed (make setup installs it --no-deps)")
    path = pathlib.Path(spec.submodule_search_locations[0]) / "bpe_simple_vocab_16e6.txt.gz"
    merges = gzip.open(path).read().decode("utf-8").split("\n")[1:49152 - 256 - 2 + 1]
    merges = [tuple(m.split()) for m in merges]
    bs = list(range(ord("!"), ord("~") + 1)) + list(range(ord("¡"), ord("¬") + 1)) + list(range(ord("®"), ord("ÿ") + 1))
    cs = bs[:]
    n = 0
    for b in range(256):
        if b not in bs:
            bs.append(b)
            cs.append(256 + n)
            n += 1
    byte_chars = [chr(c) for c in cs]
    vocab = byte_chars + [v + "</w>" for v in byte_chars] + ["".join(m) for m in merges]
    vocab += ["<|startoftext|>", "<|endoftext|>"]
    return {t: i for i, t in enumerate(vocab)}, merges


def clip_tokenizer():
    from transformers import CLIPTokenizer

    vocab, merges = clip_vocab()
    return CLIPTokenizer(vocab=vocab, merges=list(merges))


def _vit(**kw):
    base = dict(hidden_size=32, intermediate_size=37, num_attention_heads=4, num_hidden_layers=2)
    base.update(kw)
    return base


def owl(dirpath: str, family: str = "owlv2", image_size: int = 64) -> str:
    import torch
    from transformers import Owlv2Config, Owlv2ForObjectDetection, Owlv2ImageProcessorPil, OwlViTConfig, \
        OwlViTForObjectDetection, OwlViTImageProcessorPil

    torch.manual_seed(0)
    cfg_cls, model_cls, proc_cls = (Owlv2Config, Owlv2ForObjectDetection, Owlv2ImageProcessorPil) if family == "owlv2" \
        else (OwlViTConfig, OwlViTForObjectDetection, OwlViTImageProcessorPil)
    cfg = cfg_cls(text_config=_vit(vocab_size=49408, max_position_embeddings=16),
                  vision_config=_vit(image_size=image_size, patch_size=16), projection_dim=32)
    model_cls(cfg).eval().save_pretrained(dirpath)
    clip_tokenizer().save_pretrained(dirpath)
    size = {"height": image_size, "width": image_size}
    proc_cls(size=size, **({} if family == "owlv2" else {"crop_size": size})).save_pretrained(dirpath)
    return dirpath


def clipseg(dirpath: str) -> str:
    import torch
    from transformers import CLIPSegConfig, CLIPSegForImageSegmentation

    torch.manual_seed(0)
    cfg = CLIPSegConfig(text_config=_vit(vocab_size=49408, max_position_embeddings=77),
                        vision_config=_vit(image_size=64, patch_size=16), projection_dim=32, reduce_dim=16,
                        extract_layers=[0, 1])
    CLIPSegForImageSegmentation(cfg).eval().save_pretrained(dirpath)
    clip_tokenizer().save_pretrained(dirpath)
    return dirpath


def grounding_dino(dirpath: str) -> str:
    import torch
    from transformers import BertTokenizerFast, GroundingDinoConfig, GroundingDinoForObjectDetection, \
        GroundingDinoImageProcessorPil

    torch.manual_seed(0)
    words = ["[PAD]", "[UNK]", "[CLS]", "[SEP]", "[MASK]", ".", "mug", "red", "handle", "box", "cup", "object"]
    vocab_path = os.path.join(dirpath, "vocab.txt")
    os.makedirs(dirpath, exist_ok=True)
    with open(vocab_path, "w") as f:
        f.write("\n".join(words) + "\n")
    tok = BertTokenizerFast(vocab_file=vocab_path)
    cfg = GroundingDinoConfig(
        backbone_config={"model_type": "swin", "embed_dim": 16, "depths": [1, 1, 1, 1], "num_heads": [1, 1, 1, 1],
                         "window_size": 4, "image_size": 64, "out_indices": [2, 3, 4]},
        text_config={"model_type": "bert", "vocab_size": len(words), "hidden_size": 32, "num_hidden_layers": 1,
                     "num_attention_heads": 2, "intermediate_size": 37, "max_position_embeddings": 64},
        d_model=32, encoder_layers=1, decoder_layers=2, encoder_attention_heads=2, decoder_attention_heads=2,
        encoder_ffn_dim=32, decoder_ffn_dim=32, num_queries=10, num_feature_levels=3, encoder_n_points=2,
        decoder_n_points=2, max_text_len=32)
    GroundingDinoForObjectDetection(cfg).eval().save_pretrained(dirpath)
    tok.save_pretrained(dirpath)
    GroundingDinoImageProcessorPil(size={"shortest_edge": 64, "longest_edge": 96}).save_pretrained(dirpath)
    return dirpath


def sam(dirpath: str) -> str:
    import torch
    from transformers import SamConfig, SamImageProcessorPil, SamModel

    torch.manual_seed(0)
    cfg = SamConfig(
        vision_config=dict(hidden_size=32, num_hidden_layers=2, num_attention_heads=2, image_size=64, patch_size=16,
                           output_channels=16, mlp_dim=37, global_attn_indexes=[1], window_size=2, num_pos_feats=8),
        prompt_encoder_config=dict(hidden_size=16, image_size=64, patch_size=16, mask_input_channels=4),
        mask_decoder_config=dict(hidden_size=16, num_hidden_layers=1, num_attention_heads=2, mlp_dim=32,
                                 iou_head_hidden_dim=16))
    SamModel(cfg).eval().save_pretrained(dirpath)
    SamImageProcessorPil(size={"longest_edge": 64}, pad_size={"height": 64, "width": 64}).save_pretrained(dirpath)
    return dirpath


def sam2(dirpath: str) -> str:
    """A tiny SAM 2 (Hiera backbone), with the preprocessor_config.json keys of facebook/sam2.1-hiera-*."""
    import os

    import torch
    from transformers import Sam2Config, Sam2Model

    torch.manual_seed(0)
    cfg = Sam2Config(
        vision_config=dict(
            backbone_config=dict(model_type="sam2_hiera_det_model", hidden_size=8, num_attention_heads=1,
                                 image_size=[128, 128], blocks_per_stage=[1, 1, 2, 1],
                                 embed_dim_per_stage=[8, 16, 32, 64], num_attention_heads_per_stage=[1, 1, 2, 2],
                                 window_size_per_stage=[4, 4, 4, 4], global_attention_blocks=[3],
                                 window_positional_embedding_background_size=[4, 4]),
            backbone_channel_list=[64, 32, 16, 8], backbone_feature_sizes=[[32, 32], [16, 16], [8, 8]],
            fpn_hidden_size=32),
        prompt_encoder_config=dict(hidden_size=32, image_size=128, patch_size=16, mask_input_channels=4),
        mask_decoder_config=dict(hidden_size=32, mlp_dim=32, num_hidden_layers=1, num_attention_heads=2,
                                 iou_head_hidden_dim=16))
    Sam2Model(cfg).eval().save_pretrained(dirpath)
    with open(os.path.join(dirpath, "preprocessor_config.json"), "w") as f:
        json.dump({"do_convert_rgb": True, "do_normalize": True, "do_rescale": True, "do_resize": True,
                   "image_mean": [0.485, 0.456, 0.406], "image_std": [0.229, 0.224, 0.225],
                   "image_processor_type": "Sam2ImageProcessorFast", "mask_size": {"height": 32, "width": 32},
                   "processor_class": "Sam2Processor", "resample": 2, "rescale_factor": 0.00392156862745098,
                   "size": {"height": 128, "width": 128}}, f)
    return dirpath


def omdet_turbo(dirpath: str) -> str:
    """A tiny OmDet-Turbo saved as the hub checkpoint is: a timm Swin backbone config ("timm_backbone",
    swin_tiny_patch4_window7_224 with smaller sizes), timm-named backbone weights, the real CLIP tokenizer,
    the DetrImageProcessor settings of omlab/omdet-turbo-swin-tiny-hf (64 x 64 here instead of 640)."""
    import os

    import torch
    from transformers import OmDetTurboConfig

    from anypart.detector.backends.omdet import build_model

    torch.manual_seed(0)
    cfg = OmDetTurboConfig(
        backbone_config={"model_type": "timm_backbone", "backbone": "swin_tiny_patch4_window7_224",
                         "out_indices": [1, 2, 3], "img_size": 64, "always_partition": True,
                         "embed_dim": 8, "depths": [1, 1, 1, 1], "num_heads": [1, 1, 2, 2], "window_size": 2},
        text_config={"model_type": "clip_text_model", "hidden_size": 48, "intermediate_size": 37,
                     "num_hidden_layers": 1, "num_attention_heads": 2, "projection_dim": 32,
                     "max_position_embeddings": 77},
        image_size=64, text_projection_in_dim=48, text_projection_out_dim=48, task_encoder_hidden_dim=32,
        class_embed_dim=48, num_queries=20, encoder_hidden_dim=32, vision_features_channels=[32, 32, 32],
        encoder_in_channels=[16, 32, 64], encoder_attention_heads=2, encoder_dim_feedforward=32,
        decoder_hidden_dim=32, decoder_num_heads=2, decoder_num_layers=1, decoder_dim_feedforward=32,
        decoder_num_points=2, disable_custom_kernels=True)
    build_model(cfg).eval().save_pretrained(dirpath)
    clip_tokenizer().save_pretrained(dirpath)
    with open(os.path.join(dirpath, "preprocessor_config.json"), "w") as f:
        json.dump({"do_convert_annotations": True, "do_normalize": True, "do_pad": False, "do_rescale": False,
                   "do_resize": True, "format": "coco_detection", "image_mean": [123.675, 116.28, 103.53],
                   "image_processor_type": "DetrImageProcessor", "image_std": [58.395, 57.12, 57.375],
                   "processor_class": "OmDetTurboProcessor", "resample": 2, "rescale_factor": 0.00392156862745098,
                   "size": {"height": 64, "width": 64}}, f)
    return dirpath
