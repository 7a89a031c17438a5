"""The one registry of configuration checks (hcs_pipeline.config.checks.CHECKS): every check is in it, and
its row alone says whether its message refuses or warns."""

import inspect
import re

import pytest

from hcs_pipeline.config import checks, validation
from hcs_pipeline.config.checks import CHECKS, Check
from hcs_pipeline.config.settings import ConfigError

from factories import valid_config


def test_every_check_of_the_module_is_a_row_of_the_registry():
    functions = {f for name, f in inspect.getmembers(checks, inspect.isfunction) if f.__module__ == checks.__name__}
    of_a_subject = {f for f in functions if list(inspect.signature(f).parameters) == ["s"]}
    assert of_a_subject == {c.test for c in CHECKS}
    assert {c.over for c in CHECKS} == {"raw", "written", "study", "case"}


@pytest.mark.parametrize("over", ["raw", "written", "study", "case"])
def test_a_rows_kind_decides_whether_its_message_refuses_or_warns(monkeypatch, over):
    said = lambda s: f"looked at {s.where if s.case else 'the study'}"  # noqa: E731
    monkeypatch.setattr(validation, "CHECKS", (Check(said, over, warns=True),))
    expected = "looked at cases[0] (a)" if over == "case" else "looked at the study"
    assert validation.validate_config(valid_config()) == [expected]
    monkeypatch.setattr(validation, "CHECKS", (Check(said, over),))
    with pytest.raises(ConfigError, match=re.escape(expected)):
        validation.validate_config(valid_config())
