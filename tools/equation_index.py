"""Write theory/EQUATIONS.md: each equation label of the paper, its number in the paper, and the
functions of the theory package that cite it.

The numbers follow revtex's rules: one per equation or multline environment (split has none of
its own), one per eqnarray row, none for \\nonumber rows; the appendix numbers (A1), (A2), ...

Run: python tools/equation_index.py [PAPER.tex]
(default: ../shared/paper/hydrodynamics-viscoelastic-granular-gases.tex beside the checkout)
"""

import ast
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PAPER = ROOT.parent / "shared" / "paper" / "hydrodynamics-viscoelastic-granular-gases.tex"
_ENV = re.compile(r"\\begin\{(equation|eqnarray|multline)\}(.*?)\\end\{\1\}|\\appendix", re.S)
_LABEL = re.compile(r"\\label\{([^}]+)\}")
_CITE = re.compile(r"``([A-Za-z0-9:()_\-]+)``")


def equation_numbers(tex):
    """{label: number as printed, e.g. '12' or 'A3'}."""
    numbers, count, prefix = {}, 0, ""
    for m in _ENV.finditer(tex):
        if m.group(0) == "\\appendix":
            count, prefix = 0, "A"
            continue
        rows = m.group(2).split("\\\\") if m.group(1) == "eqnarray" else [m.group(2)]
        for row in rows:
            if "\\nonumber" in row or not row.strip():
                continue
            count += 1
            for label in _LABEL.findall(row):
                numbers[label] = f"{prefix}{count}"
    return numbers


def citations(package):
    """{label: [module.function, ...]} from the docstrings and comments of the package's modules."""
    cited = {}
    for path in sorted(package.glob("*.py")):
        text = path.read_text()
        tree = ast.parse(text)
        places = [(f"{path.stem}", ast.get_docstring(tree) or "")]
        for node in ast.walk(tree):
            if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
                source = ast.get_source_segment(text, node) or ""
                places.append((f"{path.stem}.{node.name}", source))
        lines = text.splitlines()
        for i, line in enumerate(lines):  # "#:" comments document the constant assigned after them
            if line.startswith("#:"):
                following = next((text for text in lines[i + 1 :] if not text.startswith("#:")), "")
                target = following.split("=")[0].strip()
                if target.isidentifier():
                    places.append((f"{path.stem}.{target}", line))
        for name, source in places:
            for label in _CITE.findall(source):
                cited.setdefault(label, [])
                if name not in cited[label]:
                    cited[label].append(name)
    return cited


def index_markdown(tex, package):
    numbers = equation_numbers(tex)
    cited = citations(package)
    lines = [
        "# Equation index",
        "",
        'N. V. Brilliantov and T. Pöschel, "Hydrodynamics and transport coefficients for granular gases",',
        "Phys. Rev. E **67**, 061304 (2003), doi:10.1103/PhysRevE.67.061304.",
        "",
        "Each label of the paper's LaTeX source, the equation's number in the paper, and where the",
        "`theory` package uses it. Written by `python tools/equation_index.py`; a test checks that it",
        "is current.",
        "",
        "| label | paper Eq. | cited in |",
        "|---|---|---|",
    ]
    for label, number in numbers.items():
        where = ", ".join(f"`{w}`" for w in cited.get(label, [])) or "-"
        lines.append(f"| `{label}` | ({number}) | {where} |")
    return "\n".join(lines) + "\n"


def main(argv):
    paper = Path(argv[1]) if len(argv) > 1 else PAPER
    (ROOT / "theory" / "EQUATIONS.md").write_text(index_markdown(paper.read_text(), ROOT / "theory"))


if __name__ == "__main__":
    main(sys.argv)
