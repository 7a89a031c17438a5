"""Write docs/configuration.md from workflow/schemas/config.schema.yaml, so that the page cannot drift
from the schema the pipeline validates against (tests/pipeline/config/test_config_reference.py compares them).

    python3 tools/config_reference.py
"""

import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
PAGE = ROOT / "docs" / "configuration.md"
_BOUNDS = (
    ("minimum", ">= {}"),
    ("exclusiveMinimum", "> {}"),
    ("maximum", "<= {}"),
    ("exclusiveMaximum", "< {}"),
    ("minItems", "at least {} items"),
    ("maxItems", "at most {} items"),
    ("pattern", "matches `{}`"),
)


def _type(spec):
    if "enum" in spec:
        return " or ".join(f"`{v}`" for v in spec["enum"])
    kind = spec.get("type", "")
    if kind == "array" and "items" in spec:
        return f"list of {_type(spec['items'])}"
    return kind


def _limits(spec):
    found = [text.format(spec[key]) for key, text in _BOUNDS if key in spec]
    if spec.get("type") == "array" and "items" in spec:
        found += [f"each {text.format(spec['items'][key])}" for key, text in _BOUNDS[:4] if key in spec["items"]]
    if spec.get("uniqueItems"):
        found.append("unique")
    return "; ".join(found)


def _rows(properties, required, prefix=""):
    for key, spec in properties.items():
        name = f"{prefix}{key}"
        default = f"`{spec['default']}`" if "default" in spec and spec["default"] != {} else ""
        required_mark = "yes" if key in required else ""
        description = spec.get("description", "").replace("|", "\\|").replace("\n", " ")
        yield f"| `{name}` | {_type(spec)} | {required_mark} | {default} | {_limits(spec)} | {description} |"
        if spec.get("type") == "object" and "properties" in spec:
            yield from _rows(spec["properties"], spec.get("required", []), f"{name}.")
        if spec.get("type") == "array" and spec.get("items", {}).get("type") == "object":
            items = spec["items"]
            yield from _rows(items["properties"], items.get("required", []), f"{name}[].")


def page():
    schema = yaml.safe_load(SCHEMA.read_text())
    lines = [
        "# Configuration reference",
        "",
        "Generated from `workflow/schemas/config.schema.yaml` by `python3 tools/config_reference.py`; do not edit.",
        "The pipeline validates every configuration against this schema (which also fills in the defaults) and",
        "then runs the checks that span fields (`workflow/hcs_pipeline/config/checks.py`) before any job starts.",
        "",
        " ".join(schema["description"].split()),
        "",
        "**A configuration file is code to Snakemake**, like a Snakefile: run only files you trust. Snakemake "
        "reads a `--configfile` before the pipeline sees it: a file with `__use_yte__: true` has its "
        "expressions evaluated by Snakemake then, and the pipeline's refusal of such a file comes after that "
        "(it is kept, so that nothing runs on it, but it cannot undo what Snakemake's loader did). YAML that "
        "Snakemake's loader cannot read (a syntax error, deep nesting, a binary or UTF-16 file) fails there, "
        "with Snakemake's own message, which may speak of tabs where there are none. The pipeline checks the "
        "file as written next: its size, tags other than YAML's plain types, numbers YAML 1.1 would misread "
        "(010, 08, 1:00), keys given twice (a warning); YAML's merge key `<<: *anchor` is accepted.",
        "",
        "| key | type | required | default | limits | meaning |",
        "|---|---|---|---|---|---|",
        *_rows(schema["properties"], schema.get("required", [])),
        "",
    ]
    return "\n".join(lines)


if __name__ == "__main__":
    PAGE.parent.mkdir(exist_ok=True)
    PAGE.write_text(page())
    sys.exit(0)
