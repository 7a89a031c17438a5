"""Run data that proves where it came from.

A run's LIGGGHTS outputs are sealed in its ``run.json``: the run's origin (the fingerprint of its case's
settings and its seed) and the SHA-256 of its files (:data:`RUN_FILES`), and a hash of
``run.json`` itself.  Every later file of a run or a case (``timeseries.csv``, ``ensemble.csv``) has a
stamp beside it, ``<file>.origin.json``, with its origin and its SHA-256.  A rule checks both before it
reads a file: a changed value, a file copied from another case or seed, or a seed folder linked to another
seed's is refused with the file named (:class:`ProvenanceError`).

A study's table (comparison.csv, beyond.csv, ...) is made from other files rather than from one case's
settings: its stamp's origin is the SHA-256 of every file it was made from (:func:`sources_origin`), so an
edited table, or one copied from another study, is refused where it is read (:func:`verify_made`).

Every stamp is a declared output of the rule that writes its file.  A refused file is moved aside (to
``<file>.refused``) with its stamp, so the next run of the workflow makes it again: the damage heals instead
of failing the same way.

A rule's own code is named by :func:`code_version`, so that Snakemake reruns it when the modules its
script imports change (its code trigger sees the script alone).
"""

import ast
import hashlib
import json
from functools import cache
from pathlib import Path

__all__ = [
    "ProvenanceError",
    "sha256",
    "fingerprint",
    "origin",
    "seal_run",
    "verify_run",
    "stamp",
    "verify",
    "sources_origin",
    "stamp_made",
    "verify_made",
    "stamp_path",
    "set_aside",
    "refuse_identical",
    "RUN_FILES",
    "code_version",
]

#: The files of a run that its run.json seals (by their names in the run's folder).
RUN_FILES = ("moments.txt", "collisions.csv.gz", "pair_distances.csv")
#: The project's packages and where they live, relative to the checkout
_PACKAGES = {"theory": Path("theory"), "hcs_pipeline": Path("workflow/hcs_pipeline")}


class ProvenanceError(RuntimeError):
    """A file that is not what its seal or stamp says; the message names the file and what differs."""


def sha256(path):
    digest = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def fingerprint(*parts):
    """SHA-256 of the files (Path) and values (anything JSON can write) a result depends on."""
    digest = hashlib.sha256()
    for part in parts:
        digest.update(sha256(part).encode() if isinstance(part, Path) else json.dumps(part, sort_keys=True).encode())
    return digest.hexdigest()


def origin(settings, seed=None):
    """The origin of a case's files (``seed`` None) or of one run's: the case's settings
    (``config.case_settings``) and the seed."""
    return {"case": settings["case"]["name"], "seed": seed, "settings": fingerprint(settings)}


def _content_hash(record):
    return fingerprint({key: value for key, value in record.items() if key != "content_sha256"})


def seal_run(stats, folder, run_origin):
    """``stats`` (a run.json's content) with the run's origin, the hashes of its files and its own hash."""
    sealed = {**stats, "origin": run_origin, "sha256": {name: sha256(Path(folder) / name) for name in RUN_FILES}}
    return {**sealed, "content_sha256": _content_hash(sealed)}


def _through_a_link(path):
    """Whether ``path`` or a folder on its way is a symbolic link (then removing it would damage the
    linked folder's files)."""
    return any(part.is_symlink() for part in (path, *path.parents) if part != Path("."))


def set_aside(paths, remade):
    """Move the refused files ``paths`` to ``<file>.refused`` (kept to look at) and remove their stamps, unless
    reached through a link; the healing clause of a refusal's message: the next run that needs them makes
    ``remade`` again (Snakemake remakes a missing file only for a job that has to run: the refusing job's
    outputs are gone, so the next run that asks for them does)."""
    paths = [Path(p) for p in paths]
    if any(_through_a_link(p) for p in paths):
        return "it is reached through a symbolic link: replace the link by the folder's own files"
    for p in paths:
        if p.exists():
            p.replace(f"{p}.refused")
        stamp_path(p).unlink(missing_ok=True)
    names = " and ".join(p.name for p in paths)
    aside = " and ".join(f"{p.name}.refused" for p in paths)
    return f"{names} moved to {aside}, so that the next run makes {remade} again"


def verify_run(run_json, run_origin):
    """The run.json content, after checking its own hash, its origin and the hashes of the files it seals.
    A refused run's run.json is set aside, so the next run runs it again; a run of another seed or case,
    its initial.json as well, so that its initial state is made again too."""
    path = Path(run_json)

    def refuse(reason, also=(), about=path):
        raise ProvenanceError(f"{about}: {reason}; {set_aside([path, *also], 'the run')}")

    try:
        record = json.loads(path.read_text())
    except (OSError, ValueError) as err:
        refuse(f"not readable as a run's record ({err})")
    if not isinstance(record, dict) or record.get("content_sha256") != _content_hash(record):
        refuse("its content does not match its own hash (edited after the run)")
    for key in ("case", "seed", "settings"):
        found = record.get("origin", {}).get(key)
        if found != run_origin[key]:
            refuse(
                f"its origin's {key} is {found!r}, expected {run_origin[key]!r} (another seed's or case's run)",
                also=[path.parent / "initial.json"],
            )
    for name in RUN_FILES:
        found = sha256(path.parent / name) if (path.parent / name).is_file() else "missing"
        if found != record["sha256"].get(name):
            expected = record["sha256"].get(name)
            refuse(f"its SHA-256 is {found!r}, expected {expected!r} (changed after the run)", about=path.parent / name)
    return record


def refuse_identical(digests):
    """``digests``: {seed: SHA-256 of its run's file}; two seeds with the same content are not independent."""
    seen = {}
    for seed, digest in digests.items():
        if digest in seen:
            raise ProvenanceError(f"seeds {seen[digest]} and {seed} have identical runs: not independent samples")
        seen[digest] = seed


def stamp_path(path):
    """Where the stamp of ``path`` lies: ``<path>.origin.json``."""
    return Path(f"{path}.origin.json")


def stamp(path, file_origin):
    """Write the stamp of ``path``: its origin and its SHA-256."""
    stamp_path(path).write_text(json.dumps({"origin": file_origin, "sha256": sha256(path)}, indent=2))


def sources_origin(paths):
    """The origin of a table made from the files ``paths`` (their SHA-256 by path; folders are skipped)."""
    return {"made_from": {str(p): sha256(p) for p in sorted({str(p) for p in paths}) if Path(p).is_file()}}


def stamp_made(path, sources):
    """Stamp ``path``, a table made from the files ``sources`` (a rule's input), for :func:`verify_made`."""
    stamp(path, sources_origin(sources))


def _refuse(path, reason):
    """Refuse ``path``: set it aside (:func:`set_aside`), so that the next run makes it again, and raise."""
    raise ProvenanceError(f"{path}: {reason}; {set_aside([path], Path(path).name)}")


def _stamp_record(path):
    try:
        record = json.loads(stamp_path(path).read_text())
    except (OSError, ValueError) as err:
        _refuse(path, f"its stamp {stamp_path(path).name} is missing or unreadable ({err})")
    if not isinstance(record, dict) or not isinstance(record.get("origin"), dict):
        _refuse(path, f"its stamp {stamp_path(path).name} is not a stamp")
    return record


def _check_content(path, record):
    found = sha256(path)
    if found != record.get("sha256"):
        _refuse(
            path, f"its SHA-256 is {found!r}, expected {record.get('sha256')!r} (changed, or copied from elsewhere)"
        )
    return found


def verify(path, file_origin):
    """Check ``path`` against its stamp: the same origin, the same content; returns its SHA-256."""
    path = Path(path)
    record = _stamp_record(path)
    for key in ("case", "seed", "settings"):
        if record["origin"].get(key) != file_origin[key]:
            reason = f"its origin's {key} is {record['origin'].get(key)!r}, expected {file_origin[key]!r}"
            if file_origin["seed"] is None:
                _refuse(path, f"{reason} (copied from elsewhere)")
            # a run's file from another run: its folder is another seed's or case's, so the run is made again
            run_files = [path.parent / name for name in ("run.json", "initial.json") if (path.parent / name).exists()]
            raise ProvenanceError(f"{path}: {reason} (another run's); {set_aside([path, *run_files], 'the run')}")
    return _check_content(path, record)


def verify_made(path):
    """Check a study's table against its stamp: the same content, and every file it was made from still the
    one it was made from (a table copied from another study was made from that study's files); returns its
    SHA-256."""
    path = Path(path)
    record = _stamp_record(path)
    sources = record["origin"].get("made_from")
    if not isinstance(sources, dict):
        _refuse(path, f"its stamp {stamp_path(path).name} does not say what the table was made from")
    for source, digest in sources.items():
        found = sha256(source) if Path(source).is_file() else "missing"
        if found != digest:
            _refuse(
                path,
                f"it was made from {source}, whose SHA-256 is now {found!r}, not {digest!r} "
                "(the table is not this study's, or not of its current inputs)",
            )
    return _check_content(path, record)


def _module_name(path, root):
    """The dotted name of the project's module at ``path`` (``None`` outside the packages), and whether it
    is a package's ``__init__``."""
    for name, folder in _PACKAGES.items():
        try:
            parts = path.relative_to(root / folder).with_suffix("").parts
        except ValueError:
            continue
        is_package = parts[-1:] == ("__init__",)
        return ".".join((name, *parts[: -1 if is_package else None])), is_package
    return None, False


def _files_of(name, root):
    """The files that importing the dotted ``name`` runs: every package ``__init__`` on the way down and the
    module itself (``x.py`` or ``x/__init__.py``)."""
    top, *rest = name.split(".")
    if top not in _PACKAGES:
        return
    folder = root / _PACKAGES[top]
    yield folder / "__init__.py"
    for i, part in enumerate(rest):
        folder = folder / part
        if (folder / "__init__.py").is_file():
            yield folder / "__init__.py"
        elif i == len(rest) - 1:
            yield folder.with_suffix(".py")


def _local_imports(path, tree, root):
    """The project's module files that the module at ``path`` imports, in packages nested to any depth."""
    module, is_package = _module_name(path, root)
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            base = node.module
            if node.level:  # relative: from the module's own package, node.level - 1 packages up
                if module is None:
                    continue
                package = module.split(".") if is_package else module.split(".")[:-1]
                parent = package[: len(package) - (node.level - 1)]
                base = ".".join(parent + ([node.module] if node.module else []))
            names = [base, *(f"{base}.{a.name}" for a in node.names)]
        elif isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        else:
            continue
        for name in names:
            yield from (candidate for candidate in _files_of(name, root) if candidate.is_file())


def code_version(script, root):
    """SHA-256 of the code a rule's ``script`` runs: its syntax tree and those of the project's modules it
    imports, directly or not.  Comments and layout do not change it; docstrings do."""
    root = Path(root)
    todo, seen, digest = [Path(script)], set(), hashlib.sha256()
    while todo:
        path = todo.pop()
        if path in seen:
            continue
        seen.add(path)
        tree_bytes, imports = _module_facts(path, root, path.read_text())
        digest.update(tree_bytes)
        todo.extend(sorted(set(imports) - seen, reverse=True))
    return digest.hexdigest()


@cache
def _module_facts(path, root, text):
    """(the bytes code_version hashes of one module, the project's modules it imports), once per content: the
    Snakefile asks for every rule's version, and their scripts share most modules."""
    tree = ast.parse(text, filename=str(path))
    return str(path.relative_to(root)).encode() + ast.dump(tree).encode(), tuple(_local_imports(path, tree, root))
