"""theory/EQUATIONS.md is current: regenerated from the paper and the package, it is unchanged."""

import importlib.util
import re

import pytest

from paths import ROOT

_spec = importlib.util.spec_from_file_location("equation_index", ROOT / "tools" / "equation_index.py")
equation_index = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(equation_index)


@pytest.mark.skipif(not equation_index.PAPER.exists(), reason="the paper (../shared/paper) is not beside the checkout")
def test_equation_index_is_current():
    tex = equation_index.PAPER.read_text()
    assert equation_index.index_markdown(tex, ROOT / "theory") == (ROOT / "theory" / "EQUATIONS.md").read_text()


def test_revtex_numbering_rules():
    tex = r"""\begin{equation}\label{a}x\end{equation}
\begin{eqnarray}\label{b} y \\ z \nonumber \\ \label{c} w \end{eqnarray}
\begin{multline}\label{d} u \\ v \end{multline}
\appendix
\begin{equation}\label{e} t \end{equation}"""
    assert equation_index.equation_numbers(tex) == {"a": "1", "b": "2", "c": "3", "d": "4", "e": "A1"}


#: An equation cited in a docstring or comment: "Eq. ``label``", "Eqs. ``a``, ``b``" or "Eqs. ``a``-``b``".
_EQUATION_CITE = re.compile(r"Eqs?\.\s+((?:``[^`]+``(?:\s*(?:,|-|–|and|or)\s*)?)+)")


def cited_equations(paths):
    """{label: [files]} of every equation label the files cite after "Eq." or "Eqs."."""
    cited = {}
    for path in paths:
        for match in _EQUATION_CITE.finditer(path.read_text()):
            for label in re.findall(r"``([^`]+)``", match.group(1)):
                cited.setdefault(label, []).append(str(path))
    return cited


@pytest.mark.skipif(not equation_index.PAPER.exists(), reason="the paper (../shared/paper) is not beside the checkout")
def test_every_cited_equation_is_a_label_of_the_paper():
    labels = set(re.findall(r"\\label\{([^}]+)\}", equation_index.PAPER.read_text()))
    paths = sorted([*(ROOT / "theory").glob("*.py"), *(ROOT / "workflow" / "hcs_pipeline").rglob("*.py")])
    cited = cited_equations(paths)
    assert len(cited) > 20  # the package cites the paper throughout
    assert {label: files for label, files in cited.items() if label not in labels} == {}


def test_the_citation_pattern_reads_lists_and_ranges(tmp_path):
    path = tmp_path / "probe.py"
    path.write_text('"""Eq. ``a``; Eqs. ``b``, ``c`` and ``d``-``e``; not a citation: ``f``."""\n')
    assert sorted(cited_equations([path])) == ["a", "b", "c", "d", "e"]
