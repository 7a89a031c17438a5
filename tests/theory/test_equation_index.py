"""theory/EQUATIONS.md is current: regenerated from the paper and the package, it is unchanged."""

import importlib.util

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
