"""The ``hf-lm`` resolver: a causal language model by Hugging Face id (or a local folder) asked for JSON.

Looked up offline first (``anypart.weights``: ``--model-dir``, ``$ANYPART_MODELS_DIR/hf-lm``, the Hugging Face
cache); without weights it is MissingWeights (FAILED_PRECONDITION naming the id and how to get it), as every
model backend. Its answer is validated: the object must be words of the instruction and the part a short word
phrase; anything else falls back to the rules, and the resolution says so.
"""
from __future__ import annotations

import json
import re

from dataclasses import replace

from anypart.instructions import Resolution
from anypart.instructions.affordances import QUALIFIERS, TASKS
from anypart.instructions.rules import RulesResolver, _against, normalise

PROMPT = ("Extract what a robot should grasp. Answer with JSON only: "
          '{{"object": "...", "part": "...", "task": "..."}}.\nInstruction: {text}\nJSON:')
MAX_NEW_TOKENS = 48
_JSON = re.compile(r"\{[^{}]{0,400}\}")


class LanguageModelResolver(RulesResolver):
    default_model_id = "Qwen/Qwen2.5-0.5B-Instruct"

    def _path(self):
        import os

        from anypart import weights

        if os.path.isdir(self.model_id):
            return self.model_id
        return weights.resolve("hf-lm", self.model_id, self.options.get("model_dir"))

    def weights_present(self) -> bool:
        return self._path() is not None

    def load(self) -> None:
        from anypart.errors import MissingWeights

        path = self._path()
        if path is None:
            raise MissingWeights("hf-lm", self.model_id,
                                 f"On a machine with internet run `huggingface-cli download {self.model_id}` and copy "
                                 f"the HF cache (~/.cache/huggingface) here, or pass --model-id with a local folder.")
        import torch
        from transformers import AutoModelForCausalLM, AutoTokenizer

        self.torch = torch
        self.tokenizer = AutoTokenizer.from_pretrained(str(path), local_files_only=True)
        self.model = AutoModelForCausalLM.from_pretrained(str(path), local_files_only=True).eval()
        self.loaded = True

    def generate(self, text: str) -> str:
        tok = self.tokenizer(PROMPT.format(text=text), return_tensors="pt")
        with self.torch.inference_mode():
            out = self.model.generate(**tok, max_new_tokens=MAX_NEW_TOKENS, do_sample=False,
                                      pad_token_id=self.tokenizer.pad_token_id or self.tokenizer.eos_token_id or 0)
        return self.tokenizer.decode(out[0, tok["input_ids"].shape[1]:], skip_special_tokens=True)

    def resolve(self, text: str, objects=None) -> Resolution:
        t = normalise(text)  # the same bounds and errors as the rules
        raw = self.generate(t)
        m = _JSON.search(raw)
        fallback = super().resolve(text)  # the rules' reading: qualifiers, and the answer when the model's is unusable
        try:
            got = json.loads(m.group(0)) if m else None
        except json.JSONDecodeError:
            got = None
        ok = (isinstance(got, dict) and isinstance(got.get("object"), str) and isinstance(got.get("part"), str)
              and got["object"].strip() and set(got["object"].lower().split()) <= set(t.split())
              and re.fullmatch(r"[a-z][a-z ]{0,30}", got["part"].strip().lower() or "-"))
        if not ok:
            return _against(replace(fallback, backend="hf-lm",
                                    rule=f"language model answer unusable ({raw[:60]!r}); rules: {fallback.rule}"), objects)
        part = got["part"].strip().lower()
        task = str(got.get("task") or "").strip().lower()
        task = task if task in TASKS else ""
        obj = " ".join(w for w in got["object"].strip().lower().split() if w not in QUALIFIERS)
        return _against(Resolution(obj or fallback.object, part, (part,), task, fallback.qualifiers,
                                   f"language model {self.model_id}", 0.8, True, "hf-lm"), objects)
