"""A configuration file as the user wrote it, checked before Snakemake's values are: its size, no
``__use_yte__``, no YAML 1.1 octal or sexagesimal numbers (:func:`check_config_file`), and keys given twice
in one mapping, which YAML itself keeps silently, the last one winning (:func:`duplicate_keys`)."""

import math
import re
from pathlib import Path

import yaml

from .settings import ConfigError

__all__ = ["check_config_file", "duplicate_keys", "MAX_CONFIG_BYTES"]


class _DuplicateKeyLoader(yaml.SafeLoader):
    pass


def _mapping_with_duplicates(loader, node, deep=False):
    seen = set()
    for key_node, _ in node.value:
        if key_node.tag == _MERGE:  # '<<: *anchor' merges a mapping: its keys may be overridden here
            continue
        key = loader.construct_object(key_node, deep=deep)
        if isinstance(key, (str, int, float, bool)) and key in seen:
            loader.duplicates.append(f"{key!r} (line {key_node.start_mark.line + 1})")
        if isinstance(key, (str, int, float, bool)):
            seen.add(key)
    return yaml.SafeLoader.construct_mapping(loader, node, deep)


_DuplicateKeyLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _mapping_with_duplicates)


def duplicate_keys(path):
    """Keys that appear twice in one mapping of a YAML file (YAML keeps the last one silently)."""
    loader = _DuplicateKeyLoader(Path(path).read_text())
    loader.duplicates = []
    try:
        loader.get_single_data()
    finally:
        loader.dispose()
    return sorted(loader.duplicates, key=lambda text: int(text.rsplit("line ", 1)[1].rstrip(")")))


#: A configuration file larger than this is refused before it is parsed (a configuration is a few kB).
MAX_CONFIG_BYTES = 1_000_000

_LEADING_ZERO = re.compile(r"^[-+]?0[0-9_]+$")  # YAML 1.1 reads 010 as 8, and 08 as the string '08'
_MERGE = "tag:yaml.org,2002:merge"
#: The tags a configuration's values may carry: YAML's own plain types (any other, e.g. !!python/name:, asks
#: a loader to build an object, which a configuration never needs).
_PLAIN_TAGS = {f"tag:yaml.org,2002:{t}" for t in ("str", "int", "float", "bool", "null", "seq", "map", "merge")}

_SEXAGESIMAL = re.compile(r"^[-+]?[0-9][0-9_]*(:[0-5]?[0-9])+(\.[0-9_]*)?$")  # and 1:00 as 60


def _nodes(node, path=""):
    """(where, node) of every node below ``node`` (keys included), depth first; a node an alias repeats is
    visited once."""
    seen, todo = set(), [(path, node)]
    while todo:
        where, node = todo.pop()
        if id(node) in seen:
            continue
        seen.add(id(node))
        yield where, node
        if isinstance(node, yaml.MappingNode):
            for key, value in reversed(node.value):
                name = key.value if isinstance(key, yaml.ScalarNode) else "?"
                todo += [(f"{where}.{name}" if where else str(name), value), (where, key)]
        elif isinstance(node, yaml.SequenceNode):
            todo += [(f"{where}[{i}]", value) for i, value in reversed(list(enumerate(node.value)))]


def check_config_file(path):
    """A configuration file as a user wrote it: at most :data:`MAX_CONFIG_BYTES`, no ``__use_yte__``
    (Snakemake would evaluate its expressions), no number in YAML 1.1's octal (010) or sexagesimal
    (1:00) form, and ``cases``, if present, a non-empty list."""
    path = Path(path)
    size = path.stat().st_size
    if size > MAX_CONFIG_BYTES:
        raise ConfigError(f"{path}: {size} bytes, more than a configuration needs ({MAX_CONFIG_BYTES})")
    root = yaml.compose(path.read_text())
    if root is None:
        return
    if not isinstance(root, yaml.MappingNode):
        raise ConfigError(f"{path}: must be a mapping of keys to values")
    keys = {k.value: v for k, v in root.value}
    if "__use_yte__" in keys:
        raise ConfigError(
            f"{path}: __use_yte__ = {keys['__use_yte__'].value!r}: expressions in configuration files are refused"
        )
    cases = keys.get("cases")
    if cases is not None and (not isinstance(cases, yaml.SequenceNode) or not cases.value):
        raise ConfigError(
            f"{path}: cases = {yaml.safe_load(yaml.serialize(cases))!r}: must be a non-empty list of cases"
        )
    for where, node in _nodes(root):
        if node.tag not in _PLAIN_TAGS:
            raise ConfigError(
                f"{path}: {where or 'the file'}: the tag {node.tag} is refused: a configuration holds plain values"
            )
        if not isinstance(node, yaml.ScalarNode) or node.style is not None:
            continue
        if _LEADING_ZERO.match(node.value):
            read, decimal = yaml.safe_load(node.value), int(node.value.replace("_", ""), 10)
            how = (
                f"as {read!r} (octal); write {read!r}, or {decimal} if that is meant"
                if isinstance(read, int)
                else (f"as the string {read!r}; write {decimal}")
            )
            raise ConfigError(f"{path}: {where} = {node.value}: YAML 1.1 reads a number with a leading zero {how}")
        if _SEXAGESIMAL.match(node.value):
            read = yaml.safe_load(node.value)
            if isinstance(read, (int, float)) and not math.isnan(read):
                raise ConfigError(
                    f"{path}: {where} = {node.value}: YAML 1.1 reads this as {read!r}; write {read!r} (or quote it)"
                )
