"""The standalone folder of a chain: its sources as text and the one function that writes it.

:func:`folder_sources` gives ``{filename: text}``: the chain's model library
(:func:`gidsym.codegen.library.model_library_sources`: ``NAME.h``, ``NAME.c``, ``NAME_batch.c``),
``example.c`` with its input ``example_input.csv`` (:func:`example_inputs`: deterministic valid
frames, :func:`example_csv`), a ``Makefile``, a ``CMakeLists.txt`` and a ``README.md``. Every file
says in its first lines that gidsym generated it (:data:`GENERATED_MARK`), from which template,
with the chain's hash. :func:`write_folder` writes them into a folder (each file atomically)
with a manifest of what it wrote (:data:`MANIFEST`), refusing a folder of someone else's
files, and replaces or removes only files the manifest lists and that are unedited since.
Nothing here compiles.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Dict, Iterator, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from .._fs import write_atomic
from ..core import spatial
from ..core.signature import Signature
from ..errors import ChainError, InputError
from ..model.chain import Chain
from . import folder_check, folder_derivatives, folder_simd
from .library import c_name_field, chain_context, chain_origin, check_c_name, model_library_sources
from .mex import mex_sources
from .names import check_folder_name
from .templates import render

#: Number of frames in the example input of a standalone folder.
EXAMPLE_FRAMES = 4


def example_inputs(chain: Chain, entry: str = "quaternion", T: int = EXAMPLE_FRAMES) -> Dict[str, np.ndarray]:
    """Deterministic batch inputs for the example program (not a motion: random but valid
    states, unit quaternions with consistent derivatives), rounded to 9 significant digits."""
    rng = np.random.default_rng(2004)
    n = chain.n
    q = rng.normal(size=(T, n, 4))
    q /= np.linalg.norm(q, axis=-1, keepdims=True)
    omega = rng.uniform(-3, 3, (T, n, 3))
    alpha = rng.uniform(-20, 20, (T, n, 3))
    Q: Tuple[Any, ...] = tuple(q[..., k] for k in range(4))
    W: Tuple[Any, ...] = (0.0 * omega[..., 0],) + tuple(omega[..., k] for k in range(3))
    A: Tuple[Any, ...] = (0.0 * alpha[..., 0],) + tuple(alpha[..., k] for k in range(3))
    qd: Tuple[Any, ...] = tuple(0.5 * x for x in spatial.quat_mul(W, Q))
    qdd = tuple(0.5 * (a + b) for a, b in zip(spatial.quat_mul(A, Q), spatial.quat_mul(W, qd)))
    arrays: Dict[str, np.ndarray] = {
        "p": rng.uniform(-1, 1, (T, n, 3)),
        "q": q,
    }
    if entry == "quaternion":
        arrays.update(pddot=rng.uniform(-10, 10, (T, n, 3)), qdot=np.stack(qd, -1), qddot=np.stack(qdd, -1))
    else:
        arrays.update(omega=omega, alpha=alpha, acom=rng.uniform(-10, 10, (T, n, 3)))
    for load in chain.loads:
        arrays[f"cop_{load}"] = rng.uniform(-0.5, 0.5, (T, 3))
        arrays[f"grf_{load}"] = rng.uniform(-100, 100, (T, 3)) + np.array([0.0, 0.0, 700.0])
        arrays[f"grm_{load}"] = rng.uniform(-5, 5, (T, 3))
    out = {k: np.array([[float(f"{x:.9g}") for x in row] for row in v.reshape(T, -1)]).reshape(v.shape)
           for k, v in arrays.items()}
    out["gravity"] = np.array([0.0, 0.0, -9.81])
    return out


def example_csv(chain: Chain, entry: str, origin: str) -> Tuple[str, List[str]]:
    """The example input as CSV text (a ``#`` banner, a header, one row per frame: the per-frame
    slots in slot order, then the gravity) and its column names."""
    sig = Signature(chain, entry=entry)
    data = example_inputs(chain, entry)
    cols: List[str] = []
    blocks = []
    for s in sig.inputs:
        if s.per_frame:
            cols += s.component_names(chain)
            blocks.append(data[s.name].reshape(EXAMPLE_FRAMES, -1))
    cols += ["gravity.x", "gravity.y", "gravity.z"]
    blocks.append(np.tile(data["gravity"], (EXAMPLE_FRAMES, 1)))
    table = np.concatenate(blocks, axis=1)
    lines = [
        "# GENERATED FILE: DO NOT EDIT. Written by gidsym (gidsym/codegen/folder.py, example_csv)",
        f"# for {origin}.",
        "# One row per frame: the per-frame inputs in the batch layout of the header, then gravity.",
        ",".join(cols),
    ]
    lines += [",".join(f"{x:.9g}" for x in row) for row in table]
    return "\n".join(lines) + "\n", cols


def _c_string_rows(names: Sequence[str], per_row: int = 6) -> List[str]:
    """The initialiser lines of a C array of the strings ``names``, ``per_row`` a line."""
    quoted = [f'"{nm}"' for nm in names]
    rows = [", ".join(quoted[i:i + per_row]) for i in range(0, len(quoted), per_row)]
    return [r + ("," if i < len(rows) - 1 else "") for i, r in enumerate(rows)]


def folder_sources(chain: Chain, entry: str = "quaternion", form: str = "lean",
                   name: Optional[str] = None, jacobians: Sequence[str] = (), regressor: bool = False,
                   jacobian_layout: str = "dense", simd: bool = False, mex: bool = False) -> Dict[str, str]:
    """``{filename: text}`` of the standalone folder of a chain (see the module docstring).

    ``jacobians`` (groups ``bsp``, ``kinematics``, ``loads``, ``gravity``), ``regressor``,
    ``jacobian_layout``: the derivative functions of :mod:`gidsym.codegen.folder_derivatives`
    and the self-test ``NAME_check.c`` (:mod:`gidsym.codegen.folder_check`, ``make check``);
    ``simd``: ``NAME_simd.h/.c`` (:mod:`gidsym.codegen.folder_simd`); ``mex``: the MATLAB/Octave
    gateways (:mod:`gidsym.codegen.mex`)."""
    field = c_name_field(chain, name)
    name = check_folder_name(field, check_c_name(chain, name), mex, error=ChainError)
    functions, files = model_library_sources(chain, entry, form, name)
    origin = chain_origin(chain, entry, form)
    csv, cols = example_csv(chain, entry, origin)
    sig = Signature(chain, entry=entry)
    per_frame = [{"name": s.name, "size": s.size(chain.n)} for s in sig.inputs if s.per_frame]
    q_column = cols.index(sig.input("q").component_names(chain)[0])
    sources = [f"{name}.c", f"{name}_batch.c"]
    derivatives = folder_derivatives.derivative_functions(chain, entry, form, name, jacobians, regressor,
                                                          jacobian_layout)
    if jacobian_layout != "dense" and not derivatives:
        raise InputError(f"--jacobian-layout {jacobian_layout}: the folder has no derivative function to lay out; "
                         "add --jacobians GROUP,... or --regressor")
    if derivatives:
        files.update(folder_derivatives.derivative_sources(chain, derivatives, entry, form, name, jacobian_layout))
        sources += [f"{name}_derivatives.c", f"{name}_derivatives_batch.c"]
    if simd:
        files.update(folder_simd.simd_sources(chain, entry, form, name, origin, model=functions[0]))
        sources.append(f"{name}_simd.c")
    check = bool(derivatives) or simd
    if check:
        files[f"{name}_check.c"] = folder_check.check_source(chain, name, origin, [p.name for p in functions[0].inputs],
                                                     example_inputs(chain, entry), derivatives, jacobian_layout,
                                                     simd, entry)
    if mex:
        files.update(mex_sources(chain, entry, form, name, origin, derivatives, jacobian_layout))
    documented = [{"name": fn.name, "doc": fn.doc} for fn in functions]
    derived = [{"name": d.spec.name, "doc": d.c.doc} for d in derivatives]
    ctx = dict(origin=origin, name=name, chain=chain_context(chain), entry=entry,
               column_rows=_c_string_rows(cols), n_columns=len(cols), per_frame=per_frame, q_column=q_column,
               inputs=[p.name for p in functions[0].inputs], sources=sources, check=check, simd=simd, mex=mex,
               derivatives=derived)
    files["example.c"] = render("example.c.j2", **ctx)
    files["example_input.csv"] = csv
    files["Makefile"] = render("Makefile.j2", **ctx)
    files["CMakeLists.txt"] = render("CMakeLists.txt.j2", **ctx)
    files["README.md"] = render("README.md.j2", functions=documented + derived, **ctx)
    return dict(sorted(files.items()))


#: What the first lines of every file gidsym generates say (the banners of ``templates/``).
GENERATED_MARK = "GENERATED FILE: DO NOT EDIT. Written by gidsym"

#: The record, inside a standalone folder, of the files gidsym wrote there (name → SHA-256).
MANIFEST = ".gidsym-manifest.json"


def is_generated(path: Path) -> bool:
    """Whether ``path`` carries gidsym's banner in its first lines (a file gidsym generated,
    or a copy of one: only the :data:`MANIFEST` says which files gidsym wrote under their names)."""
    try:
        with open(path, "rb") as fh:
            head = fh.read(512).decode("utf-8", "replace")
    except OSError:
        return False
    return GENERATED_MARK in head


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def _file_sha256(path: Path) -> Optional[str]:
    try:
        return _sha256(path.read_bytes()) if path.is_file() else None
    except OSError:
        return None


def read_manifest(folder: Path) -> Dict[str, List[str]]:
    """``{file name: [SHA-256 of the content(s) gidsym wrote]}`` of a standalone folder (empty
    when it has no readable manifest: a folder written before manifests, or none). A second
    hash is the content of a regeneration that was interrupted."""
    try:
        data = json.loads((folder / MANIFEST).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    files = data.get("files") if isinstance(data, dict) else None
    if not isinstance(files, dict):
        return {}
    out: Dict[str, List[str]] = {}
    for name, h in files.items():
        hashes = h if isinstance(h, list) else [h]
        if isinstance(name, str) and "/" not in name and name not in ("", ".", "..") and all(isinstance(x, str) for x in hashes):
            out[name] = list(hashes)
    return out


def _write_manifest(folder: Path, files: Mapping[str, Sequence[str]]) -> None:
    body = {"gidsym": "the files gidsym wrote in this folder under their own names (name: sha256); "
                      "gidsym generate replaces or removes only these, and only unedited",
            "files": {k: (list(v) if len(v) > 1 else v[0]) for k, v in sorted(files.items())}}
    write_atomic(folder / MANIFEST, json.dumps(body, indent=1) + "\n")


@dataclass
class Written:
    """What :func:`write_folder` did: the files written (``paths``), the stale files it removed
    (``removed``: written by gidsym before, not generated now, unedited) and those it kept
    (``kept``: stale but edited since gidsym wrote them, now the user's)."""

    paths: List[Path] = field(default_factory=list)
    removed: List[Path] = field(default_factory=list)
    kept: List[Path] = field(default_factory=list)

    def __iter__(self) -> Iterator[Path]:
        return iter(self.paths)


def write_folder(chain: Chain, out_dir: Union[str, Path], entry: str = "quaternion", form: str = "lean",
         name: Optional[str] = None, **options: Any) -> Written:
    """Write the standalone folder of ``chain`` into ``out_dir`` (each file atomically) and the
    :data:`MANIFEST` of what it wrote. ``options``: those of :func:`folder_sources`
    (``jacobians``, ``regressor``, ``jacobian_layout``, ``simd``, ``mex``).

    ``out_dir`` is created if needed. An existing folder must be empty or one gidsym wrote (a
    manifest, or files with gidsym's banner). Only files gidsym wrote under their own names
    (listed in the manifest) are replaced or removed, and only when unedited since:

    * a file of this folder's set is replaced if the manifest records its content, or (a folder
      written before manifests) it has gidsym's banner; a file of that name that gidsym did not
      write, or that was edited since, raises :class:`~gidsym.errors.InputError` naming it,
      before anything is written;
    * a file the manifest lists that this chain does not have (another name, another chain) is
      removed if unedited, else kept (``Written.kept``) and dropped from the manifest;
    * every other file (build products, the user's, copies of generated files under other
      names) is left alone.

    A folder of other files only, or a path that is a file, raises
    :class:`~gidsym.errors.InputError`."""
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise InputError(f"output folder {out}: exists and is not a folder; give a new or empty folder")
    files = folder_sources(chain, entry, form, name, **options)
    new = {fname: _sha256(text.encode()) for fname, text in files.items()}
    recorded = read_manifest(out) if out.is_dir() else {}
    if out.is_dir():
        entries = [p for p in out.iterdir() if p.name != MANIFEST]
        if entries and not recorded and not any(p.is_file() and is_generated(p) for p in entries):
            raise InputError(
                f"output folder {out} is not empty and holds no file generated by gidsym "
                f"({', '.join(sorted(p.name for p in entries)[:5])}{', ...' if len(entries) > 5 else ''}): "
                f"refusing to write into it; give a new or empty folder"
            )
    blocked = []
    for fname in files:
        target = out / fname
        if not target.exists() and not target.is_symlink():
            continue
        h = _file_sha256(target) if not target.is_symlink() else None
        if h is not None and (h == new[fname] or h in recorded.get(fname, ())):
            continue
        if h is not None and fname not in recorded and not recorded and is_generated(target):
            continue  # a folder written before manifests: its generated files
        why = "edited since gidsym wrote it" if fname in recorded else "not written by gidsym"
        blocked.append(f"{fname} ({why})")
    if blocked:
        raise InputError(f"output folder {out}: refusing to overwrite {', '.join(blocked)}; move or delete "
                         "it (a file gidsym generates is regenerated from the chain file, not edited), then regenerate")
    # record the new contents first: a regeneration killed half way leaves files the next one replaces
    pending = {k: list(dict.fromkeys(v + [new[k]] if k in new else v)) for k, v in recorded.items()}
    pending.update({k: [h] for k, h in new.items() if k not in recorded})
    out.mkdir(parents=True, exist_ok=True)
    _write_manifest(out, pending)
    result = Written()
    for fname, text in files.items():
        write_atomic(out / fname, text)
        result.paths.append(out / fname)
    for fname in sorted(set(recorded) - set(files)):  # generated for another chain or name
        p = out / fname
        if p.is_symlink() or not p.is_file():
            continue
        if _file_sha256(p) in recorded[fname]:
            p.unlink()
            result.removed.append(p)
        else:
            result.kept.append(p)
    _write_manifest(out, {k: [h] for k, h in new.items()})
    return result
