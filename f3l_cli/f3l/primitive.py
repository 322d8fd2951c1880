"""Primitives as data: what a step produces, what a mix reads, what the run directory stores.

A primitive maps some of the structure's states to some of its parameters. Its learnable form
is the engine's :class:`~f3l_cli.crkr.Baseline` (a sum of kernel expansions, each with its own
kernel, plus the last round and pool a unit needs to continue), stored in the engine's one form
for expansions (:mod:`f3l_cli.crkr.expansions`). A merge through a user's
combining function, or a ⊕ over primitives that read different states, has no such form: it is
kept as its parts and can be evaluated and fixed, but not learned further.
"""

from __future__ import annotations

import hashlib
import json
import os
from dataclasses import dataclass

import numpy as np

from f3l_cli.crkr import Baseline
from f3l_cli.crkr.expansions import (
    baseline_from_arrays,
    carried_arrays,
    expansion_arrays,
    expansion_kernels,
    expansions_from_arrays,
)
from f3l_cli.errors import StoredFileError
from f3l_cli.storage import check_header, read_npz, write_npz

FORMAT = "f3l-primitive"
COLUMNS = "columns:"  # the stored ``combine`` of a branch of a composite: "columns:0,2"
VERSION = 1


@dataclass(frozen=True, eq=False)
class Primitive:
    """A named mapping from ``states`` to ``parameters`` (names, in the structure's order)."""

    name: str
    states: tuple[str, ...]
    parameters: tuple[str, ...]
    baseline: Baseline | None = None  # the learnable form
    parts: tuple["Primitive", ...] = ()  # a combination that is not a single kernel sum
    combine: str = "oplus"
    columns: tuple[int, ...] = ()  # a branch of a composite: these output columns of its one part

    @property
    def learnable(self) -> bool:
        return self.baseline is not None

    def __call__(self, states: np.ndarray, state_names: tuple[str, ...]) -> np.ndarray:
        """Outputs (q, len(parameters)) at full structure states (q, len(state_names))."""
        from f3l_cli.f3l.mix import combine_outputs  # mix depends on primitives, not the reverse
        states = np.atleast_2d(np.asarray(states, dtype=float))
        if self.baseline is not None:
            if not self.baseline.expansions:  # nothing learned (every rollout rejected): zero offsets
                return np.zeros((states.shape[0], len(self.parameters)))
            cols = [state_names.index(s) for s in self.states]
            return self.baseline.mean(states[:, cols])
        if self.columns:
            return self.parts[0](states, state_names)[:, list(self.columns)]
        return combine_outputs(self.combine, [p(states, state_names) for p in self.parts],
                               [p.parameters for p in self.parts], self.parameters)

    # -- stored form: arrays + JSON, never pickle ------------------------------------------
    def arrays(self) -> tuple[dict[str, np.ndarray], dict]:
        arrays: dict[str, np.ndarray] = {}
        meta: dict = {"format": FORMAT, "version": VERSION, "name": self.name, "states": list(self.states),
                      "parameters": list(self.parameters),
                      "combine": COLUMNS + ",".join(map(str, self.columns)) if self.columns else self.combine}
        if self.baseline is not None:
            b = self.baseline
            meta["kernels"] = expansion_kernels(b.expansions)
            meta["n_samples"] = int(b.n_samples)
            arrays.update(expansion_arrays(b.expansions))
            arrays.update(carried_arrays(b))
        meta["parts"] = []
        for j, part in enumerate(self.parts):
            sub_arrays, sub_meta = part.arrays()
            meta["parts"].append(sub_meta)
            arrays.update({f"part{j}/{k}": v for k, v in sub_arrays.items()})
        return arrays, meta

    @classmethod
    def from_arrays(cls, arrays: dict[str, np.ndarray], meta: dict) -> "Primitive":
        what = f"primitive {meta.get('name', '?')}"
        check_header(meta, FORMAT, VERSION, what)
        missing = [k for k in ("name", "states", "parameters") if k not in meta]
        if missing:
            raise StoredFileError(f"{what}: damaged header (no {', '.join(missing)})")
        baseline = None
        if "kernels" in meta:
            dims = len(meta["states"]), len(meta["parameters"])
            exps = expansions_from_arrays(arrays, meta["kernels"], dims, what)
            baseline = baseline_from_arrays(arrays, exps, int(meta["n_samples"]))
        parts = tuple(cls.from_arrays({k.split("/", 1)[1]: v for k, v in arrays.items() if k.startswith(f"part{j}/")}, m)
                      for j, m in enumerate(meta.get("parts", [])))
        combine = meta.get("combine", "oplus")
        columns = tuple(int(c) for c in combine[len(COLUMNS):].split(",")) if combine.startswith(COLUMNS) else ()
        return cls(meta["name"], tuple(meta["states"]), tuple(meta["parameters"]), baseline, parts,
                   "oplus" if columns else combine, columns)

    def fingerprint(self) -> str:
        """SHA-256 over the arrays (names, dtypes, shapes, bytes) and the kernels: equal iff bit-identical."""
        arrays, meta = self.arrays()
        h = hashlib.sha256()
        h.update(json.dumps({k: meta.get(k) for k in ("states", "parameters", "combine", "kernels", "n_samples")},
                            sort_keys=True).encode())
        for key in sorted(arrays):
            a = np.ascontiguousarray(arrays[key])
            h.update(f"{key}|{a.dtype.str}|{a.shape}".encode())
            h.update(a.tobytes())
        return h.hexdigest()

    def save(self, path: str | os.PathLike) -> None:
        arrays, meta = self.arrays()
        write_npz(path, arrays, meta)

    @classmethod
    def load(cls, path: str | os.PathLike) -> "Primitive":
        arrays, meta = read_npz(path)
        return cls.from_arrays(arrays, meta)
