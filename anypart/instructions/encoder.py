"""The ``encoder`` resolver: the rules, with an instruction whose verb the table does not know mapped to the task
of its nearest example sentence (``affordances.TASK_EXAMPLES``) by the project's frozen sentence encoder
(all-MiniLM-L6-v2, ``anypart.lite.text``; needs torch)."""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from anypart.instructions.affordances import TASK_EXAMPLES
from anypart.instructions.rules import RulesResolver

MIN_SIMILARITY = 0.55  # below this cosine similarity an unknown verb keeps the rules' reading (by the sentence's shape)


class EncoderResolver(RulesResolver):
    def load(self) -> None:
        from anypart.lite.text import TextEncoder

        self.encoder = TextEncoder()  # MissingWeights (FAILED_PRECONDITION) without the weights package
        self.examples = [(task, ex) for task, exs in TASK_EXAMPLES.items() for ex in exs]
        self.example_emb = self.encoder.encode([ex for _, ex in self.examples])
        self.loaded = True

    def unknown_task(self, t: str, object_phrase: str) -> tuple[str, str, float] | None:
        """The task of the nearest example sentence, the object said as "it" ("tip the water out of it")."""
        query = t.replace(object_phrase, "it") if object_phrase else t
        sims = self.example_emb @ self.encoder.encode([query])[0]
        k = int(np.argmax(sims))
        if sims[k] < MIN_SIMILARITY:
            return None
        task, ex = self.examples[k]
        return task, f"encoder: {query!r} ~ {ex!r} ({sims[k]:.2f}), task {task}", float(sims[k]) * 0.9

    def resolve(self, text, objects=None):
        return replace(super().resolve(text, objects), backend="encoder")
